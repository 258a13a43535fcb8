#pragma once
// Typed, located reading of one TOML table of a scene (not installed: toml++ stays private).
//
// Every getter records its key as known at this level, whether the key is present or not;
// finish() then reports the keys that nothing asked for, with the nearest known key. Every
// problem goes to the shared DiagnosticList with file, line, column and key path, so a scene's
// errors are all reported together. Known keys are also recorded in a normalised form
// ("cell[].body.radius") for the documentation check.
#include <toml++/toml.h>

#include <functional>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "common/error.h"
#include "common/types.h"
#include "common/units.h"
#include "scene/scene.h"

namespace filosim::scene_internal {

/// How every message about an absent required key starts (a misspelt key replaces it).
inline constexpr std::string_view kMissingKey = "required key is missing";

struct ReadContext {
  std::string file;  ///< as shown in messages
  DiagnosticList* diagnostics = nullptr;
  std::set<std::string>* known_keys = nullptr;  ///< normalised paths; may be null
};

class TableReader {
 public:
  /// `table` may be null (an absent optional table): every getter then returns nothing.
  TableReader(const toml::table* table, std::string path, std::string normalised_path,
              ReadContext* context, const toml::source_region* region = nullptr);

  bool present() const { return table_ != nullptr; }
  bool has(std::string_view key) const;
  /// Whether the key is present and holds a string (for keys that take a word or a vector).
  bool holds_string(std::string_view key) const;
  const std::string& path() const { return path_; }
  SourceLocation location() const;                      ///< of the table itself
  SourceLocation location(std::string_view key) const;  ///< of a key's value (or the table)

  // Scalars. A missing optional key returns nothing; `required` adds an error when missing.
  std::optional<double> quantity(std::string_view key, Dimension d, bool required = false);
  double quantity_or(std::string_view key, Dimension d, double fallback);
  std::optional<double> number(std::string_view key, bool required = false);
  double number_or(std::string_view key, double fallback);
  std::optional<long long> integer(std::string_view key, bool required = false);
  std::optional<bool> boolean(std::string_view key);
  bool boolean_or(std::string_view key, bool fallback);
  std::optional<std::string> string(std::string_view key, bool required = false);
  /// A string that must be one of `choices` (the nearest one is suggested otherwise).
  std::optional<std::string> choice(std::string_view key, const std::vector<std::string>& choices);
  std::vector<std::string> string_list(std::string_view key,
                                       const std::vector<std::string>& choices);

  // Vectors: ["1 um", "2 um", "0 um"], { value = [1, 2, 0], unit = "um" }, or for
  // dimensionless keys [1, 2, 0].
  std::optional<Vec3> vector(std::string_view key, Dimension d, bool required = false);
  std::optional<Vec3i> int_vector(std::string_view key);
  /// A value or a [min, max] pair (min <= max).
  std::optional<Range> range(std::string_view key, Dimension d, bool required = false);
  std::optional<IntRange> int_range(std::string_view key);

  /// A sub-table (inline or not); absent gives a reader with present() == false.
  TableReader table(std::string_view key);
  /// An array of tables (each with its path "key[i]", i from 1).
  std::vector<TableReader> table_array(std::string_view key);
  /// Keys of a table of named entries ([materials.NAME]): each value must be a table.
  std::vector<std::pair<std::string, TableReader>> named_tables();

  /// Reports keys that no getter asked for, with "did you mean".
  void finish();

  void error(std::string_view key, std::string message) const;
  /// Whether an error was reported at the key, or (or_below) inside it.
  bool failed(std::string_view key, bool or_below = true) const;
  void warning(std::string_view key, std::string message) const;

 private:
  const toml::node* get(std::string_view key);
  std::string key_path(std::string_view key) const;
  std::optional<double> quantity_of(const toml::node& node, std::string_view key, Dimension d,
                                    std::string_view part);

  const toml::table* table_;
  std::string path_;
  std::string normalised_path_;
  ReadContext* context_;
  const toml::source_region* region_;
  std::vector<std::string> asked_;
};

/// "1.5", "\"2 um\"", "[...]", "table": what a TOML node holds, for messages.
std::string describe(const toml::node& node);

}  // namespace filosim::scene_internal
