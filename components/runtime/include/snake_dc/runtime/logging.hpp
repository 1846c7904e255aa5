#pragma once
/// Minimal rclcpp-style logging to stderr: "[INFO] [1700000000.123456789] [/snake/hal]: message".

#include <string>

namespace snake_dc::runtime {

enum class LogLevel { kDebug, kInfo, kWarn, kError };

/// Writes one line (thread safe). Debug lines only when SNAKE_DC_LOG_LEVEL=debug.
void log(LogLevel level, const std::string& logger, const std::string& message);

}  // namespace snake_dc::runtime
