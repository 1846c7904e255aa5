#pragma once
/// Friction-offset calibration: the mean of A_d - A0 while the robot runs on open ground.
/// Ground friction alone shifts the amplitude by a roughly constant amount; subtracting that
/// offset c keeps the absition integral at zero when nothing obstructs the body.

namespace snake_dc::control {

/// Weighted running mean of amplitude deviations (rad); weights are window body coverage.
class FrictionCalibration {
 public:
  void reset() { weighted_sum_ = 0.0; weight_ = 0.0; }
  /// Adds one window-step sample: deviation A_d - A0 (rad) with weight >= 0.
  void add(double deviation, double weight) {
    weighted_sum_ += weight * deviation;
    weight_ += weight;
  }
  /// True once any weight has been added.
  bool has_samples() const { return weight_ > 0.0; }
  /// The mean deviation, rad (0 without samples).
  double offset() const { return weight_ > 0.0 ? weighted_sum_ / weight_ : 0.0; }

 private:
  double weighted_sum_ = 0.0;
  double weight_ = 0.0;
};

}  // namespace snake_dc::control
