#include "snake_dc/runtime/logging.hpp"

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <mutex>

namespace snake_dc::runtime {

namespace {

std::atomic<int>& threshold() {
  static std::atomic<int> level{[] {
    const char* v = std::getenv("SNAKE_DC_LOG_LEVEL");
    const auto parsed = log_level_from_string(v == nullptr ? "" : v);
    return static_cast<int>(parsed.value_or(LogLevel::kInfo));
  }()};
  return level;
}

}  // namespace

std::optional<LogLevel> log_level_from_string(const std::string& text) {
  if (text == "debug") return LogLevel::kDebug;
  if (text == "info") return LogLevel::kInfo;
  if (text == "warn") return LogLevel::kWarn;
  if (text == "error") return LogLevel::kError;
  return std::nullopt;
}

void set_log_level(LogLevel level) { threshold().store(static_cast<int>(level)); }

void log(LogLevel level, const std::string& logger, const std::string& message) {
  if (static_cast<int>(level) < threshold().load()) return;
  static std::mutex mutex;
  const char* names[] = {"DEBUG", "INFO", "WARN", "ERROR"};
  const auto ns =
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch()).count();
  std::lock_guard<std::mutex> lock(mutex);
  std::fprintf(stderr, "[%s] [%lld.%09lld] [%s]: %s\n", names[static_cast<int>(level)],
               static_cast<long long>(ns / 1000000000), static_cast<long long>(ns % 1000000000), logger.c_str(),
               message.c_str());
}

}  // namespace snake_dc::runtime
