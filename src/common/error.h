#pragma once
// The three kinds of failure: broken internal invariants are assertions; bad
// user input throws InputError, which names file, line, column and key path; numerical trouble
// throws NumericalError (or is returned as a status where the caller can report and go on).
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace filosim {

/// Where in the user's input something was found. line/column are 1-based, 0 = unknown.
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;
  std::string key_path;  ///< e.g. "cell[1].filopodia.length"; array entries count from 1
};

/// One message about the input, with where it points.
struct Diagnostic {
  SourceLocation where;
  std::string message;
};

/// "file:line:column: key: message" (parts that are unknown are left out).
std::string format_diagnostic(const Diagnostic& d);

/// Bad input (scene, mesh file, command line). Carries every problem found, not just the first.
class InputError : public std::runtime_error {
 public:
  explicit InputError(std::vector<Diagnostic> diagnostics);
  InputError(SourceLocation where, const std::string& message);
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

 private:
  std::vector<Diagnostic> diagnostics_;
};

/// A numerical failure that cannot be continued from (NaN, an indefinite system, ...).
class NumericalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Collects diagnostics while reading input, so all problems are reported together.
class DiagnosticList {
 public:
  void error(SourceLocation where, std::string message);
  void warning(SourceLocation where, std::string message);
  bool has_errors() const { return !errors_.empty(); }
  /// Whether an error was reported at `key_path` or, with `or_below`, at a key inside it
  /// ("cell[1].body" covers "cell[1].body.center"): checks that build on a key that already
  /// failed stay quiet, so each mistake is reported once.
  bool has_error_at(std::string_view key_path, bool or_below = false) const;
  /// Removes the first error at exactly `key_path` whose message starts with `prefix`; whether
  /// there was one (a "required key is missing" that an unknown key's suggestion explains).
  bool remove_error(std::string_view key_path, std::string_view prefix);
  const std::vector<Diagnostic>& errors() const { return errors_; }
  const std::vector<Diagnostic>& warnings() const { return warnings_; }
  /// Throws InputError with every error collected so far, if there is any.
  void throw_if_errors() const;

 private:
  std::vector<Diagnostic> errors_;
  std::vector<Diagnostic> warnings_;
};

}  // namespace filosim
