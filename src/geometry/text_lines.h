#pragma once
// Line-by-line reading of a text file with line numbers and whitespace-split fields, for the
// mesh readers' error messages ("file:line: ...").
#include <charconv>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "common/error.h"

namespace filosim {

/// Where in a file: its path and 1-based line (0 = the file as a whole).
inline SourceLocation file_location(const std::filesystem::path& file, int line = 0) {
  SourceLocation where;
  where.file = file.string();
  where.line = line;
  return where;
}

/// The whole file as bytes; InputError naming the file if it cannot be read.
std::string read_file_bytes(const std::filesystem::path& file);

class TextLines {
 public:
  TextLines(std::filesystem::path file, std::string text);

  /// The next line (without its end-of-line characters), or false at the end.
  bool next(std::string_view& line);
  /// The next line, split at whitespace; InputError "unexpected end of file" at the end.
  std::vector<std::string_view> fields(std::string_view what);
  int line_number() const { return line_; }

  /// InputError at the current line.
  [[noreturn]] void fail(const std::string& message) const;

  template <class T>
  T number(std::string_view field, std::string_view what) const {
    T value{};
    const char* end = field.data() + field.size();
    const auto [ptr, ec] = std::from_chars(field.data(), end, value);
    if (ec != std::errc() || ptr != end) {
      fail("expected " + std::string(what) + ", found \"" + std::string(field) + "\"");
    }
    return value;
  }

 private:
  std::filesystem::path file_;
  std::string text_;
  std::size_t pos_ = 0;
  int line_ = 0;
};

/// Splits at spaces, tabs and line ends.
std::vector<std::string_view> split_fields(std::string_view text);

}  // namespace filosim
