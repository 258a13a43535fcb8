#pragma once
// Logging to stderr through spdlog, kept out of public headers so that users of the installed
// libraries need no spdlog of their own.
#include <string_view>

namespace filosim {

enum class LogLevel { debug, info, warning, error, off };

/// Sets the level of filosim's stderr logger (info by default; --quiet: warnings and errors).
void set_log_level(LogLevel level);
void log_debug(std::string_view message);
void log_info(std::string_view message);
void log_warning(std::string_view message);
void log_error(std::string_view message);

}  // namespace filosim
