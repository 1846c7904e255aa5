#pragma once
/// Friction-offset calibration: the mean of A_d - A0 while the robot runs on open ground.
/// Ground friction alone shifts the amplitude by a roughly constant amount; subtracting that
/// offset c keeps the absition integral at zero when nothing obstructs the body.

namespace snake_dc::controller {

class DirectionalComplianceController;

/// Weighted running mean of amplitude deviations (rad); weights are window body coverage.
class FrictionCalibration {
 public:
  void reset() {
    weighted_sum_ = 0.0;
    weight_ = 0.0;
  }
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

/// The startup schedule: calibrate for `duration` s of gait time from the first step, then use the
/// measured offsets. One schedule for the controller component and snake_experiment, so both run
/// the same controller.
class StartupCalibration {
 public:
  /// `duration` s of gait time; <= 0: no calibration.
  explicit StartupCalibration(double duration = 0.0) : duration_(duration) {}
  /// Call before each step at gait time `time`, s: the first call starts calibrating. True then.
  bool begin_if_due(DirectionalComplianceController& controller, double time);
  /// Call after each accepted step: ends the calibration once `time` reaches its end. True then.
  bool end_if_due(DirectionalComplianceController& controller, double time);
  /// True once the offsets are measured (or when there is nothing to measure).
  bool done() const { return duration_ <= 0.0 || finished_; }
  /// Calibration length, s of gait time.
  double duration() const { return duration_; }

 private:
  double duration_ = 0.0;
  double end_ = 0.0;
  bool started_ = false;
  bool finished_ = false;
};

}  // namespace snake_dc::controller
