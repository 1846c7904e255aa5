#include "snake_dc/runtime/logging.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>

namespace snake_dc::runtime {

void log(LogLevel level, const std::string& logger, const std::string& message) {
  static const bool debug = [] {
    const char* v = std::getenv("SNAKE_DC_LOG_LEVEL");
    return v != nullptr && std::strcmp(v, "debug") == 0;
  }();
  if (level == LogLevel::kDebug && !debug) return;
  static std::mutex mutex;
  const char* names[] = {"DEBUG", "INFO", "WARN", "ERROR"};
  const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                      std::chrono::system_clock::now().time_since_epoch())
                      .count();
  std::lock_guard<std::mutex> lock(mutex);
  std::fprintf(stderr, "[%s] [%lld.%09lld] [%s]: %s\n", names[static_cast<int>(level)],
               static_cast<long long>(ns / 1000000000), static_cast<long long>(ns % 1000000000),
               logger.c_str(), message.c_str());
}

}  // namespace snake_dc::runtime
