#pragma once
/// Minimal rclcpp-style logging to stderr: "[INFO] [1700000000.123456789] [/snake/hal]: message".

#include <optional>
#include <string>

namespace snake_dc::runtime {

enum class LogLevel { kDebug, kInfo, kWarn, kError };

/// Writes one line (thread safe) if `level` is at or above the threshold (set_log_level; the
/// environment variable SNAKE_DC_LOG_LEVEL=debug|info|warn|error sets it at start; default info).
void log(LogLevel level, const std::string& logger, const std::string& message);

/// Sets the lowest level written (--log-level on the command line).
void set_log_level(LogLevel level);

/// "debug", "info", "warn" or "error" as a level; nullopt for anything else.
std::optional<LogLevel> log_level_from_string(const std::string& text);

}  // namespace snake_dc::runtime
