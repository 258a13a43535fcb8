#include "common/error.h"

#include <algorithm>

namespace filosim {

std::string format_diagnostic(const Diagnostic& d) {
  std::string out;
  if (!d.where.file.empty()) {
    out += d.where.file;
    if (d.where.line > 0) {
      out += ':';
      out += std::to_string(d.where.line);
      if (d.where.column > 0) {
        out += ':';
        out += std::to_string(d.where.column);
      }
    }
    out += ": ";
  }
  if (!d.where.key_path.empty()) {
    out += d.where.key_path;
    out += ": ";
  }
  out += d.message;
  return out;
}

namespace {
std::string join(const std::vector<Diagnostic>& diagnostics) {
  std::string out;
  for (const auto& d : diagnostics) {
    if (!out.empty()) out += "\n";
    out += format_diagnostic(d);
  }
  return out;
}
}  // namespace

InputError::InputError(std::vector<Diagnostic> diagnostics)
    : std::runtime_error(join(diagnostics)), diagnostics_(std::move(diagnostics)) {}

InputError::InputError(SourceLocation where, const std::string& message)
    : InputError(std::vector<Diagnostic>{Diagnostic{std::move(where), message}}) {}

void DiagnosticList::error(SourceLocation where, std::string message) {
  errors_.push_back({std::move(where), std::move(message)});
}

void DiagnosticList::warning(SourceLocation where, std::string message) {
  warnings_.push_back({std::move(where), std::move(message)});
}

bool DiagnosticList::has_error_at(std::string_view key_path, bool or_below) const {
  return std::any_of(errors_.begin(), errors_.end(), [&](const Diagnostic& d) {
    const std::string& k = d.where.key_path;
    if (k == key_path) return true;
    return or_below && k.size() > key_path.size() && k.compare(0, key_path.size(), key_path) == 0 &&
           (k[key_path.size()] == '.' || k[key_path.size()] == '[');
  });
}

bool DiagnosticList::remove_error(std::string_view key_path, std::string_view prefix) {
  const auto it = std::find_if(errors_.begin(), errors_.end(), [&](const Diagnostic& d) {
    return d.where.key_path == key_path && d.message.compare(0, prefix.size(), prefix) == 0;
  });
  if (it == errors_.end()) return false;
  errors_.erase(it);
  return true;
}

void DiagnosticList::throw_if_errors() const {
  if (has_errors()) throw InputError(errors_);
}

}  // namespace filosim
