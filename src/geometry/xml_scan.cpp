#include "geometry/xml_scan.h"

#include <algorithm>

#include "common/error.h"
#include "geometry/text_lines.h"

namespace filosim {

std::string XmlElement::attribute(const std::string& key, const std::string& fallback) const {
  const auto it = attributes.find(key);
  return it == attributes.end() ? fallback : it->second;
}

int line_of(std::string_view text, std::size_t offset) {
  offset = std::min(offset, text.size());
  return 1 +
         static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(offset), '\n'));
}

namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

std::string decode_entities(std::string_view v) {
  std::string out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (v[i] != '&') {
      out += v[i];
      continue;
    }
    static const std::pair<std::string_view, char> entities[] = {
        {"&quot;", '"'}, {"&apos;", '\''}, {"&amp;", '&'}, {"&lt;", '<'}, {"&gt;", '>'}};
    bool found = false;
    for (const auto& [name, c] : entities) {
      if (v.substr(i, name.size()) == name) {
        out += c;
        i += name.size() - 1;
        found = true;
        break;
      }
    }
    if (!found) out += '&';
  }
  return out;
}

class Scanner {
 public:
  Scanner(std::string_view text, const std::filesystem::path& file) : text_(text), file_(file) {}

  std::vector<XmlElement> scan() {
    std::size_t pos = 0;
    while ((pos = text_.find('<', pos)) != std::string_view::npos) {
      if (text_.substr(pos, 4) == "<!--") {
        pos = skip_past(pos, "-->");
      } else if (text_.substr(pos, 2) == "<?" || text_.substr(pos, 2) == "<!") {
        pos = skip_past(pos, ">");
      } else if (text_.substr(pos, 2) == "</") {
        pos = end_tag(pos);
      } else if (start_tag(pos)) {
        break;  // inside AppendedData: the rest is binary
      }
    }
    if (!stack_.empty() &&
        elements_[static_cast<std::size_t>(stack_.back())].name != "AppendedData") {
      fail(text_.size(), "element <" + elements_[static_cast<std::size_t>(stack_.back())].name +
                             "> is not closed");
    }
    return std::move(elements_);
  }

 private:
  [[noreturn]] void fail(std::size_t at, const std::string& message) const {
    throw InputError(file_location(file_.string(), line_of(text_, at)), message);
  }

  std::size_t skip_past(std::size_t pos, std::string_view end) const {
    const std::size_t e = text_.find(end, pos);
    if (e == std::string_view::npos) fail(pos, "unterminated markup");
    return e + end.size();
  }

  std::size_t end_tag(std::size_t pos) {
    const std::size_t close = skip_past(pos, ">");
    std::string_view name = text_.substr(pos + 2, close - 1 - (pos + 2));
    while (!name.empty() && is_space(name.back())) name.remove_suffix(1);
    if (stack_.empty() || elements_[static_cast<std::size_t>(stack_.back())].name != name) {
      fail(pos, "unexpected end tag </" + std::string(name) + ">");
    }
    elements_[static_cast<std::size_t>(stack_.back())].content_end = pos;
    stack_.pop_back();
    return close;
  }

  // Returns true when the element is <AppendedData>, whose content is not markup.
  bool start_tag(std::size_t& pos) {
    XmlElement e;
    e.line = line_of(text_, pos);
    e.parent = stack_.empty() ? -1 : stack_.back();
    std::size_t i = pos + 1;
    while (i < text_.size() && !is_space(text_[i]) && text_[i] != '>' && text_[i] != '/') ++i;
    e.name = std::string(text_.substr(pos + 1, i - pos - 1));
    bool self_closing = false;
    for (;;) {
      while (i < text_.size() && is_space(text_[i])) ++i;
      if (i >= text_.size()) fail(pos, "unterminated tag <" + e.name + ">");
      if (text_[i] == '>') break;
      if (text_.substr(i, 2) == "/>") {
        self_closing = true;
        ++i;
        break;
      }
      const std::size_t eq = text_.find('=', i);
      if (eq == std::string_view::npos || eq + 1 >= text_.size()) fail(i, "malformed attribute");
      std::string_view key = text_.substr(i, eq - i);
      while (!key.empty() && is_space(key.back())) key.remove_suffix(1);
      std::size_t q = eq + 1;
      while (q < text_.size() && is_space(text_[q])) ++q;
      if (q >= text_.size() || (text_[q] != '"' && text_[q] != '\'')) {
        fail(i, "attribute " + std::string(key) + " has no quoted value");
      }
      const std::size_t close = text_.find(text_[q], q + 1);
      if (close == std::string_view::npos) fail(i, "unterminated attribute value");
      e.attributes[std::string(key)] = decode_entities(text_.substr(q + 1, close - q - 1));
      i = close + 1;
    }
    e.content_begin = e.content_end = i + 1;
    pos = i + 1;
    elements_.push_back(std::move(e));
    if (self_closing) return false;
    stack_.push_back(static_cast<int>(elements_.size()) - 1);
    if (elements_.back().name == "AppendedData") {
      elements_.back().content_end = text_.size();
      return true;
    }
    return false;
  }

  std::string_view text_;
  const std::filesystem::path& file_;
  std::vector<XmlElement> elements_;
  std::vector<int> stack_;
};

}  // namespace

std::vector<XmlElement> scan_xml(std::string_view text, const std::filesystem::path& file) {
  return Scanner(text, file).scan();
}

}  // namespace filosim
