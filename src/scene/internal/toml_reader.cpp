#include "scene/internal/toml_reader.h"

#include <cmath>
#include <sstream>

#include "scene/suggest.h"

namespace filosim::scene_internal {
namespace {

SourceLocation at(const std::string& file, const toml::source_region& r, std::string key_path) {
  return SourceLocation{file, static_cast<int>(r.begin.line), static_cast<int>(r.begin.column),
                        std::move(key_path)};
}

std::string quoted(std::string_view s) { return "\"" + std::string(s) + "\""; }

std::string expected_quantity(Dimension d) {
  if (d == Dimension::dimensionless) return "a number";
  return "a " + std::string(dimension_name(d)) + " such as " + quoted(example_quantity(d));
}

}  // namespace

std::string describe(const toml::node& node) {
  if (const auto* s = node.as_string()) return quoted(s->get());
  if (const auto* i = node.as_integer()) return std::to_string(i->get());
  if (const auto* f = node.as_floating_point()) return format_double(f->get());
  if (const auto* b = node.as_boolean()) return b->get() ? "true" : "false";
  if (const auto* a = node.as_array()) return "an array of " + std::to_string(a->size());
  if (node.is_table()) return "a table";
  return "a date or time";
}

TableReader::TableReader(const toml::table* table, std::string path, std::string normalised_path,
                         ReadContext* context, const toml::source_region* region)
    : table_(table),
      path_(std::move(path)),
      normalised_path_(std::move(normalised_path)),
      context_(context),
      region_(region) {}

std::string TableReader::key_path(std::string_view key) const {
  if (path_.empty()) return std::string(key);
  return path_ + "." + std::string(key);
}

bool TableReader::has(std::string_view key) const {
  return table_ != nullptr && table_->get(key) != nullptr;
}

bool TableReader::holds_string(std::string_view key) const {
  const toml::node* n = table_ != nullptr ? table_->get(key) : nullptr;
  return n != nullptr && n->is_string();
}

SourceLocation TableReader::location() const {
  if (table_ != nullptr) return at(context_->file, table_->source(), path_);
  if (region_ != nullptr) return at(context_->file, *region_, path_);
  return SourceLocation{context_->file, 0, 0, path_};
}

SourceLocation TableReader::location(std::string_view key) const {
  if (table_ != nullptr) {
    if (const toml::node* n = table_->get(key)) {
      return at(context_->file, n->source(), key_path(key));
    }
  }
  SourceLocation where = location();
  where.key_path = key_path(key);
  return where;
}

void TableReader::error(std::string_view key, std::string message) const {
  context_->diagnostics->error(key.empty() ? location() : location(key), std::move(message));
}

bool TableReader::failed(std::string_view key, bool or_below) const {
  return context_->diagnostics->has_error_at(key.empty() ? path_ : key_path(key), or_below);
}

void TableReader::warning(std::string_view key, std::string message) const {
  context_->diagnostics->warning(key.empty() ? location() : location(key), std::move(message));
}

const toml::node* TableReader::get(std::string_view key) {
  asked_.emplace_back(key);
  if (context_->known_keys != nullptr) {
    context_->known_keys->insert(
        normalised_path_.empty() ? std::string(key) : normalised_path_ + "." + std::string(key));
  }
  return table_ != nullptr ? table_->get(key) : nullptr;
}

std::optional<double> TableReader::quantity_of(const toml::node& node, std::string_view key,
                                               Dimension d, std::string_view part) {
  // Scalars need no prefix; vector components and range ends say which one is wrong.
  const std::string what = part.empty() ? std::string() : std::string(part) + ": ";
  if (d == Dimension::dimensionless) {
    if (node.is_number()) {
      const double v = node.is_integer() ? static_cast<double>(node.as_integer()->get())
                                         : node.as_floating_point()->get();
      if (std::isfinite(v)) return v;
      error(key, what + "expected a finite number, found " + describe(node));
      return std::nullopt;
    }
    error(key, what + "expected a number, found " + describe(node));
    return std::nullopt;
  }
  if (const auto* s = node.as_string()) {
    std::string why;
    if (auto v = parse_quantity(s->get(), d, &why)) return v;
    error(key, what + "expected " + expected_quantity(d) + ", found " + describe(node) + " (" +
                   why + "; units of " + std::string(dimension_name(d)) + ": " + units_of(d) + ")");
    return std::nullopt;
  }
  if (node.is_number()) {
    error(key, what + "expected " + expected_quantity(d) +
                   " (quantities carry units), found the bare number " + describe(node));
    return std::nullopt;
  }
  error(key, what + "expected " + expected_quantity(d) + ", found " + describe(node));
  return std::nullopt;
}

std::optional<double> TableReader::quantity(std::string_view key, Dimension d, bool required) {
  const toml::node* n = get(key);
  if (n == nullptr) {
    if (required && present()) error(key, "required key is missing (" + expected_quantity(d) + ")");
    return std::nullopt;
  }
  return quantity_of(*n, key, d, "");
}

double TableReader::quantity_or(std::string_view key, Dimension d, double fallback) {
  return quantity(key, d).value_or(fallback);
}

std::optional<double> TableReader::number(std::string_view key, bool required) {
  return quantity(key, Dimension::dimensionless, required);
}

double TableReader::number_or(std::string_view key, double fallback) {
  return number(key).value_or(fallback);
}

std::optional<long long> TableReader::integer(std::string_view key, bool required) {
  const toml::node* n = get(key);
  if (n == nullptr) {
    if (required && present()) error(key, "required key is missing (an integer)");
    return std::nullopt;
  }
  if (const auto* i = n->as_integer()) return i->get();
  error(key, "expected an integer, found " + describe(*n));
  return std::nullopt;
}

std::optional<bool> TableReader::boolean(std::string_view key) {
  const toml::node* n = get(key);
  if (n == nullptr) return std::nullopt;
  if (const auto* b = n->as_boolean()) return b->get();
  error(key, "expected true or false, found " + describe(*n));
  return std::nullopt;
}

bool TableReader::boolean_or(std::string_view key, bool fallback) {
  return boolean(key).value_or(fallback);
}

std::optional<std::string> TableReader::string(std::string_view key, bool required) {
  const toml::node* n = get(key);
  if (n == nullptr) {
    if (required && present()) error(key, "required key is missing (a string)");
    return std::nullopt;
  }
  if (const auto* s = n->as_string()) return s->get();
  error(key, "expected a string, found " + describe(*n));
  return std::nullopt;
}

namespace {
std::string one_of(const std::vector<std::string>& choices) {
  std::string out;
  for (std::size_t i = 0; i < choices.size(); ++i) {
    if (i > 0) out += i + 1 == choices.size() ? " or " : ", ";
    out += quoted(choices[i]);
  }
  return out;
}
std::string suggestion(std::string_view word, const std::vector<std::string>& choices) {
  const std::string near = nearest(word, choices);
  return near.empty() ? "" : " (did you mean " + quoted(near) + "?)";
}
}  // namespace

std::optional<std::string> TableReader::choice(std::string_view key,
                                               const std::vector<std::string>& choices) {
  auto s = string(key);
  if (!s) return std::nullopt;
  for (const auto& c : choices) {
    if (c == *s) return s;
  }
  error(key, "expected " + one_of(choices) + ", found " + quoted(*s) + suggestion(*s, choices));
  return std::nullopt;
}

std::vector<std::string> TableReader::string_list(std::string_view key,
                                                  const std::vector<std::string>& choices) {
  std::vector<std::string> out;
  const toml::node* n = get(key);
  if (n == nullptr) return out;
  const auto* a = n->as_array();
  if (a == nullptr) {
    error(key,
          "expected an array of strings (any of " + one_of(choices) + "), found " + describe(*n));
    return out;
  }
  for (const auto& item : *a) {
    const auto* s = item.as_string();
    if (s == nullptr) {
      error(key, "expected strings (any of " + one_of(choices) + "), found " + describe(item));
      continue;
    }
    bool ok = false;
    for (const auto& c : choices) ok = ok || c == s->get();
    if (!ok) {
      error(key, "unknown entry " + quoted(s->get()) + ": expected any of " + one_of(choices) +
                     suggestion(s->get(), choices));
      continue;
    }
    for (const auto& seen : out) {
      if (seen == s->get()) error(key, quoted(s->get()) + " is listed twice");
    }
    out.push_back(s->get());
  }
  return out;
}

std::optional<Vec3> TableReader::vector(std::string_view key, Dimension d, bool required) {
  const toml::node* n = get(key);
  const std::string example = d == Dimension::dimensionless
                                  ? "[1, 0, 0]"
                                  : "[" + quoted(example_quantity(d)) + ", " +
                                        quoted(example_quantity(d)) + ", " +
                                        quoted(example_quantity(d)) + "]";
  if (n == nullptr) {
    if (required && present())
      error(key, "required key is missing (a vector such as " + example + ")");
    return std::nullopt;
  }
  if (const auto* a = n->as_array()) {
    if (a->size() != 3) {
      error(key,
            "expected a vector of 3 components such as " + example + ", found " + describe(*n));
      return std::nullopt;
    }
    Vec3 v;
    bool ok = true;
    for (int i = 0; i < 3; ++i) {
      const auto c = quantity_of(*a->get(static_cast<std::size_t>(i)), key, d,
                                 "component " + std::to_string(i + 1));
      ok = ok && c.has_value();
      v[i] = c.value_or(0.0);
    }
    return ok ? std::optional<Vec3>(v) : std::nullopt;
  }
  if (const auto* t = n->as_table(); t != nullptr && d != Dimension::dimensionless) {
    // { value = [..], unit = ".." } is a notation, not a table of keys: not recorded as keys.
    TableReader sub(t, key_path(key), normalised_path_ + "." + std::string(key), context_);
    const toml::node* values = t->get("value");
    const toml::node* unit = t->get("unit");
    sub.asked_ = {"value", "unit"};
    sub.finish();
    const auto* va = values != nullptr ? values->as_array() : nullptr;
    const auto* us = unit != nullptr ? unit->as_string() : nullptr;
    if (va == nullptr || va->size() != 3 || us == nullptr) {
      error(key, "expected { value = [x, y, z], unit = \"" + std::string(internal_unit(d)) +
                     "\" } or " + example);
      return std::nullopt;
    }
    const auto info = find_unit(us->get());
    if (!info || info->dimension != d) {
      error(key, "unit " + quoted(us->get()) + " is not a unit of " +
                     std::string(dimension_name(d)) + " (" + units_of(d) + ")");
      return std::nullopt;
    }
    Vec3 v;
    for (int i = 0; i < 3; ++i) {
      const auto c = quantity_of(*va->get(static_cast<std::size_t>(i)), key,
                                 Dimension::dimensionless, "component " + std::to_string(i + 1));
      if (!c) return std::nullopt;
      v[i] = *c * info->to_internal;
    }
    return v;
  }
  error(key, "expected a vector such as " + example + ", found " + describe(*n));
  return std::nullopt;
}

std::optional<Vec3i> TableReader::int_vector(std::string_view key) {
  const toml::node* n = get(key);
  if (n == nullptr) return std::nullopt;
  const auto* a = n->as_array();
  if (a == nullptr || a->size() != 3) {
    error(key, "expected 3 integers such as [336, 275, 18], found " + describe(*n));
    return std::nullopt;
  }
  Vec3i v;
  for (int i = 0; i < 3; ++i) {
    const auto* c = a->get(static_cast<std::size_t>(i))->as_integer();
    if (c == nullptr) {
      error(key, "component " + std::to_string(i + 1) + ": expected an integer, found " +
                     describe(*a->get(static_cast<std::size_t>(i))));
      return std::nullopt;
    }
    v[i] = static_cast<int>(c->get());
  }
  return v;
}

std::optional<Range> TableReader::range(std::string_view key, Dimension d, bool required) {
  const toml::node* n = get(key);
  if (n == nullptr) {
    if (required && present()) {
      error(key, "required key is missing (" + expected_quantity(d) + " or a range [min, max])");
    }
    return std::nullopt;
  }
  if (const auto* a = n->as_array()) {
    if (a->size() != 2) {
      error(key,
            "expected " + expected_quantity(d) + " or a range [min, max], found " + describe(*n));
      return std::nullopt;
    }
    const auto lo = quantity_of(*a->get(0), key, d, "min");
    const auto hi = quantity_of(*a->get(1), key, d, "max");
    if (!lo || !hi) return std::nullopt;
    if (*lo > *hi) {
      error(key, "range [min, max] with min > max");
      return std::nullopt;
    }
    return Range{*lo, *hi};
  }
  const auto v = quantity_of(*n, key, d, "");
  if (!v) return std::nullopt;
  return Range{*v, *v};
}

std::optional<IntRange> TableReader::int_range(std::string_view key) {
  const toml::node* n = get(key);
  if (n == nullptr) return std::nullopt;
  if (const auto* i = n->as_integer()) {
    return IntRange{static_cast<int>(i->get()), static_cast<int>(i->get())};
  }
  const auto* a = n->as_array();
  if (a != nullptr && a->size() == 2 && a->get(0)->is_integer() && a->get(1)->is_integer()) {
    const IntRange r{static_cast<int>(a->get(0)->as_integer()->get()),
                     static_cast<int>(a->get(1)->as_integer()->get())};
    if (r.min > r.max) {
      error(key, "range [min, max] with min > max");
      return std::nullopt;
    }
    return r;
  }
  error(key, "expected an integer or a range [min, max] of integers, found " + describe(*n));
  return std::nullopt;
}

TableReader TableReader::table(std::string_view key) {
  const toml::node* n = get(key);
  const std::string normalised =
      normalised_path_.empty() ? std::string(key) : normalised_path_ + "." + std::string(key);
  if (n != nullptr && !n->is_table()) {
    error(key, "expected a table, found " + describe(*n));
    n = nullptr;
  }
  return TableReader(n != nullptr ? n->as_table() : nullptr, key_path(key), normalised, context_,
                     table_ != nullptr ? &table_->source() : region_);
}

std::vector<TableReader> TableReader::table_array(std::string_view key) {
  std::vector<TableReader> out;
  const toml::node* n = get(key);
  if (n == nullptr) return out;
  const auto* a = n->as_array();
  if (a == nullptr || !a->is_array_of_tables()) {
    error(key, "expected an array of tables ([[" + key_path(key) + "]]), found " + describe(*n));
    return out;
  }
  const std::string normalised =
      (normalised_path_.empty() ? "" : normalised_path_ + ".") + std::string(key) + "[]";
  for (std::size_t i = 0; i < a->size(); ++i) {
    out.emplace_back(a->get(i)->as_table(), key_path(key) + "[" + std::to_string(i + 1) + "]",
                     normalised, context_);
  }
  return out;
}

std::vector<std::pair<std::string, TableReader>> TableReader::named_tables() {
  std::vector<std::pair<std::string, TableReader>> out;
  if (table_ == nullptr) return out;
  for (const auto& [k, node] : *table_) {
    asked_.emplace_back(k.str());
    if (!node.is_table()) {
      error(k.str(), "expected a table of properties, found " + describe(node));
      continue;
    }
    out.emplace_back(std::string(k.str()), TableReader(node.as_table(), key_path(k.str()),
                                                       normalised_path_ + ".NAME", context_));
  }
  return out;
}

void TableReader::finish() {
  if (table_ == nullptr) return;
  for (const auto& [k, node] : *table_) {
    bool known = false;
    for (const auto& a : asked_) known = known || a == k.str();
    if (known) continue;
    std::string message = "unknown key `" + std::string(k.str()) + "`";
    const std::string near = nearest(k.str(), asked_);
    // A misspelt required key is one mistake: its "missing" error goes, this one says so.
    if (!near.empty()) {
      const bool required = context_->diagnostics->remove_error(key_path(near), kMissingKey);
      message += " (did you mean `" + near + "`?" + (required ? " It is required." : "") + ")";
    }
    context_->diagnostics->error(at(context_->file, k.source(), key_path(k.str())), message);
  }
}

}  // namespace filosim::scene_internal
