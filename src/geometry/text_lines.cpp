#include "geometry/text_lines.h"

#include <fstream>
#include <sstream>

namespace filosim {

std::string read_file_bytes(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file_location(file.string()), "cannot open the file");
  std::ostringstream out;
  out << in.rdbuf();
  if (in.bad()) throw InputError(file_location(file.string()), "cannot read the file");
  return std::move(out).str();
}

TextLines::TextLines(std::filesystem::path file, std::string text)
    : file_(std::move(file)), text_(std::move(text)) {}

bool TextLines::next(std::string_view& line) {
  if (pos_ >= text_.size()) return false;
  std::size_t end = text_.find('\n', pos_);
  if (end == std::string::npos) end = text_.size();
  line = std::string_view(text_).substr(pos_, end - pos_);
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  pos_ = end + 1;
  ++line_;
  return true;
}

std::vector<std::string_view> TextLines::fields(std::string_view what) {
  std::string_view line;
  if (!next(line)) {
    ++line_;
    fail("unexpected end of file, expected " + std::string(what));
  }
  return split_fields(line);
}

void TextLines::fail(const std::string& message) const {
  throw InputError(file_location(file_.string(), line_), message);
}

std::vector<std::string_view> split_fields(std::string_view text) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  const auto space = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
  while (i < text.size()) {
    while (i < text.size() && space(text[i])) ++i;
    std::size_t j = i;
    while (j < text.size() && !space(text[j])) ++j;
    if (j > i) out.push_back(text.substr(i, j - i));
    i = j;
  }
  return out;
}

}  // namespace filosim
