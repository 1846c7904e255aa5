#pragma once
/// builtin_interfaces/Time <-> nanoseconds and seconds.

#include <cstdint>

#include "builtin_interfaces/msg/Time.h"

namespace snake_dc::runtime {

/// Nanoseconds since the epoch (or since sim start) of a ROS time.
inline std::int64_t to_ns(const builtin_interfaces::msg::Time& t) {
  return static_cast<std::int64_t>(t.sec()) * 1000000000LL + static_cast<std::int64_t>(t.nanosec());
}
/// ROS time of a nanosecond count (floor division, so nanosec stays in [0, 1e9)).
inline builtin_interfaces::msg::Time from_ns(std::int64_t ns) {
  builtin_interfaces::msg::Time t;
  std::int64_t sec = ns / 1000000000LL;
  std::int64_t rem = ns % 1000000000LL;
  if (rem < 0) {
    rem += 1000000000LL;
    --sec;
  }
  t.sec(static_cast<std::int32_t>(sec));
  t.nanosec(static_cast<std::uint32_t>(rem));
  return t;
}
/// Seconds of a ROS time.
inline double to_seconds(const builtin_interfaces::msg::Time& t) { return static_cast<double>(to_ns(t)) * 1e-9; }

}  // namespace snake_dc::runtime
