#pragma once
/// The HAL's velocity filter: module velocity is differentiated encoder data, noisy at 200 Hz.

#include <cmath>

namespace snake_dc::hal {

/// First-order low-pass on velocity, cutoff in Hz (0 disables filtering).
class VelocityFilter {
 public:
  explicit VelocityFilter(double cutoff_hz = 20.0) : cutoff_hz_(cutoff_hz) {}
  /// Filters one sample taken dt seconds after the previous one.
  double update(double velocity, double dt) {
    if (!initialised_ || cutoff_hz_ <= 0.0 || dt <= 0.0) {
      value_ = velocity;
      initialised_ = true;
      return value_;
    }
    const double rc = 1.0 / (2.0 * M_PI * cutoff_hz_);
    value_ += dt / (rc + dt) * (velocity - value_);
    return value_;
  }
  void reset() { initialised_ = false; }

 private:
  double cutoff_hz_;
  double value_ = 0.0;
  bool initialised_ = false;
};

}  // namespace snake_dc::hal
