#pragma once
/// Monotonic wall time in seconds, for timeouts and rate loops (not node/sim time).

#include <chrono>

namespace snake_dc::runtime {

/// Seconds of std::chrono::steady_clock since its epoch.
inline double steady_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace snake_dc::runtime
