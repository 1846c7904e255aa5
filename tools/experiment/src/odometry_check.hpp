#pragma once
// The controller's odometry beside the simulator's truth in a trial (closed_loop_trial.cpp).

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "snake_dc/controller/body_odometry.hpp"
#include "snake_dc/experiment/closed_loop_trial.hpp"
#include "snake_dc/geometry/virtual_chassis.hpp"
#include "snake_dc/hal/hal_core.hpp"
#include "snake_dc/robot_model/urdf_chain.hpp"
#include "snake_dc/sim/snake_simulator.hpp"

namespace snake_dc::experiment {

/// The controller's odometry beside the truth: the estimate from what the HAL reports, the truth
/// from the same virtual chassis of the true link poses, compared at the end; and the position
/// fixes of a sensor the robot does not have (PositionFixes), given to the odometry's filter.
class OdometryCheck {
 public:
  OdometryCheck(const std::string& urdf_file, const controller::OdometryParams& params, const PositionFixes& fixes = {},
                std::uint64_t seed = 0)
      : chain_(read_chain(urdf_file)),
        odometry_(chain_, params),
        fixes_(fixes),
        random_(seed ^ 0x5851f42d4c957f2dull),  // its own stream: the simulator's noise draws are unchanged
        next_fix_(fixes.period) {}
  void update(double time, const hal::JointStates& states, const sim::SnakeSimulator& simulator) {
    std::vector<std::array<double, 4>> orientations(states.imu.size());
    for (std::size_t i = 0; i < states.imu.size(); ++i) orientations[i] = states.imu[i].orientation;
    if (!odometry_.update(time, states.position, orientations, states.effort)) return;
    const sim::BodyTruth truth = simulator.body();
    std::vector<Eigen::Vector3d> points = {truth.link_positions[0]};
    for (std::size_t i = 0; i < chain_.size(); ++i) {
      const Eigen::Vector4d& q = truth.link_orientations[i + 1];
      points.push_back(truth.link_positions[i + 1] +
                       Eigen::Quaterniond(q[3], q[0], q[1], q[2]) * chain_.module_centres[i]);
    }
    truth_ = geometry::virtual_chassis(points, have_truth_ ? &truth_ : nullptr);
    if (!have_truth_) start_ = truth_.origin;
    if (time + 1e-9 >= next_check_) {  // the covariance's coverage, once a second
      next_check_ += 1.0;
      ++checks_;
      covered_ += odometry_.filter().position_distance2((truth_.origin - start_).head<2>()) <= 4.0;
    }
    if (fixes_.period > 0 && time + 1e-9 >= next_fix_) fix();
    if (have_truth_) travel_ += (truth_.origin - last_).head<2>().norm();
    last_ = truth_.origin;
    have_truth_ = true;
  }
  /// The estimate (valid after the first update) and the true chassis (valid once have_truth()).
  const controller::BodyPose& pose() const { return odometry_.pose(); }
  bool have_truth() const { return have_truth_; }
  Eigen::Vector2d true_position() const { return truth_.origin.head<2>(); }
  double true_heading() const { return std::atan2(truth_.rotation(1, 0), truth_.rotation(0, 0)); }
  void finish(TrialResult& out) const {
    if (!have_truth_) return;
    const controller::BodyPose& p = odometry_.pose();
    out.odometry.position_error = (p.position.head<2>() - (truth_.origin - start_).head<2>()).norm();
    const double yaw = std::atan2(truth_.rotation(1, 0), truth_.rotation(0, 0));
    out.odometry.heading_error = std::remainder(p.heading - yaw, 2.0 * M_PI);
    out.odometry.travel = travel_;
    out.odometry.coverage = checks_ ? static_cast<double>(covered_) / static_cast<double>(checks_) : 0.0;
    const Eigen::Matrix2d p2 = odometry_.filter().covariance().topLeftCorner<2, 2>();
    out.odometry.sigma = std::sqrt(std::max(0.0, Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(p2).eigenvalues()[1]));
  }

 private:
  // A fix of the position alone: its heading is the estimate's own with a variance that says
  // "not measured", so only the position (and what the filter correlates with it) moves.
  void fix() {
    next_fix_ += fixes_.period;
    Eigen::Vector2d measured = (truth_.origin - start_).head<2>();
    if (fixes_.sigma > 0) {  // the normal distribution needs a positive sigma
      std::normal_distribution<double> noise(0.0, fixes_.sigma);
      measured += Eigen::Vector2d(noise(random_), noise(random_));
    }
    const double variance = fixes_.sigma * fixes_.sigma;  // 0: a sure fix
    const Eigen::Matrix3d covariance = Eigen::Vector3d(variance, variance, kUnmeasured).asDiagonal();
    odometry_.correct(measured, odometry_.pose().heading, covariance);
  }
  static constexpr double kUnmeasured = 1e4;  // rad^2
  static geometry::ChainModel read_chain(const std::string& file) {
    std::ifstream in(file);
    std::stringstream text;
    text << in.rdbuf();
    return robot_model::read_urdf_chain(text.str(), file);
  }
  geometry::ChainModel chain_;
  controller::BodyOdometry odometry_;
  geometry::ChassisFrame truth_;
  Eigen::Vector3d start_ = Eigen::Vector3d::Zero(), last_ = Eigen::Vector3d::Zero();
  double travel_ = 0;
  bool have_truth_ = false;
  double next_check_ = 0.0;
  long checks_ = 0, covered_ = 0;
  PositionFixes fixes_;
  std::mt19937_64 random_;
  double next_fix_ = 0.0;
};

}  // namespace snake_dc::experiment
