// The pose filter against hand-computed values: one predicted step's mean and covariance, an
// external pose's update (the posterior of a scalar Kalman update), the covariance growing with
// the travel without updates and shrinking with a fix, refused input changing nothing; and the
// sideways loads of the held-link models against beam statics.
#include <gtest/gtest.h>

#include <cmath>

#include "snake_dc/controller/body_odometry.hpp"
#include "snake_dc/controller/pose_filter.hpp"

using namespace snake_dc::controller;

namespace {
PoseFilterParams params() {
  PoseFilterParams p;
  p.along_error = 0.4;
  p.across_error = 0.2;
  p.error_walk = 0.01;
  p.step_noise = 0.03;
  p.heading_noise = 0.002;
  p.initial_heading = 0.001;
  p.position_floor = 0.05;
  return p;
}
}  // namespace

TEST(PoseFilter, OneStepMovesByTheModelsStepAndItsCovarianceByTheErrorsItCarries) {
  const PoseFilterParams p = params();
  PoseFilter f(p);
  f.reset(M_PI / 2);  // heading +y: the step along the body goes along +y of odom
  f.predict(1.0, 0.0, 0.1, 2.0);
  EXPECT_NEAR(f.state()[PoseFilter::kX], 0.0, 1e-15);
  EXPECT_NEAR(f.state()[PoseFilter::kY], 1.0, 1e-15);
  EXPECT_NEAR(f.state()[PoseFilter::kYaw], M_PI / 2 + 0.1, 1e-15);
  const auto& c = f.covariance();
  const double floor2 = 0.05 * 0.05, white = 0.03 * 0.03 * 1.0;
  // y (along): the floor, e_along's prior times the step, the white noise; the yaw's sigma
  // turns the step sideways, into x.
  EXPECT_NEAR(c(PoseFilter::kY, PoseFilter::kY), floor2 + 0.4 * 0.4 + white, 1e-15);
  EXPECT_NEAR(c(PoseFilter::kX, PoseFilter::kX), floor2 + 0.2 * 0.2 + 0.001 * 0.001 + white, 1e-15);
  EXPECT_NEAR(c(PoseFilter::kY, PoseFilter::kAlong), 0.4 * 0.4, 1e-15);
  EXPECT_NEAR(c(PoseFilter::kX, PoseFilter::kAcross), -0.2 * 0.2, 1e-15);
  EXPECT_NEAR(c(PoseFilter::kYaw, PoseFilter::kYaw), 0.001 * 0.001 + 0.002 * 0.002 * 2.0, 1e-15);
  EXPECT_NEAR(c(PoseFilter::kAlong, PoseFilter::kAlong), 0.4 * 0.4 + 0.01 * 0.01 * 2.0, 1e-15);
  EXPECT_TRUE(c.isApprox(c.transpose(), 0.0));
}

TEST(PoseFilter, WithoutFixesTheSigmaGrowsWithTheTravelAndAFixShrinksIt) {
  PoseFilterParams p = params();
  p.error_walk = 0.0;
  p.step_noise = 0.0;
  PoseFilter f(p);
  f.reset(0.0);
  double last = 0.0;
  for (int k = 1; k <= 100; ++k) {
    f.predict(0.01, 0.0, 0.0, 0.01);  // 1 m in all, straight along x
    const double sigma_x = std::sqrt(f.covariance()(PoseFilter::kX, PoseFilter::kX));
    EXPECT_GT(sigma_x, last);
    last = sigma_x;
  }
  // A persistent relative error: the sigma along is the prior's share of the travel (not its root).
  EXPECT_NEAR(last, std::sqrt(0.05 * 0.05 + 0.4 * 0.4 * 1.0), 1e-12);
  // A fix of x only (y and yaw barely known): the scalar Kalman posterior p r / (p + r).
  const double prior = f.covariance()(PoseFilter::kX, PoseFilter::kX), r = 0.01;
  const double x_before = f.state()[PoseFilter::kX], along_before = f.state()[PoseFilter::kAlong];
  ASSERT_TRUE(f.update_pose({1.5, 0.0, 0.0}, Eigen::Vector3d(r, 1e6, 1e6).asDiagonal()));
  EXPECT_NEAR(f.covariance()(PoseFilter::kX, PoseFilter::kX), prior * r / (prior + r), 1e-9);
  EXPECT_NEAR(f.state()[PoseFilter::kX], x_before + prior / (prior + r) * (1.5 - x_before), 1e-9);
  EXPECT_EQ(f.state()[PoseFilter::kAlong], along_before) << "the model's errors are considered, not updated";
  // A sure fix: the pose becomes it.
  ASSERT_TRUE(f.update_pose({2.0, -1.0, 0.3}, Eigen::Matrix3d::Zero()));
  EXPECT_NEAR(f.state()[PoseFilter::kX], 2.0, 1e-12);
  EXPECT_NEAR(f.state()[PoseFilter::kY], -1.0, 1e-12);
  EXPECT_NEAR(f.state()[PoseFilter::kYaw], 0.3, 1e-12);
  const Eigen::Matrix3d pose_covariance = f.covariance().topLeftCorner<3, 3>();
  EXPECT_NEAR(pose_covariance.norm(), 0.0, 1e-12);
}

TEST(PoseFilter, RefusedInputChangesNothing) {
  PoseFilter f(params());
  f.reset(0.2);
  f.predict(0.5, 0.1, 0.0, 1.0);
  const PoseFilter::State x = f.state();
  const PoseFilter::Covariance c = f.covariance();
  f.predict(NAN, 0.0, 0.0, 0.01);
  f.predict(0.1, 0.0, 0.0, -0.01);
  EXPECT_FALSE(f.update_pose({NAN, 0.0, 0.0}, Eigen::Matrix3d::Identity()));
  EXPECT_FALSE(f.update_pose({1.0, 0.0, 0.0}, -Eigen::Matrix3d::Identity()));
  EXPECT_EQ(f.state(), x);
  EXPECT_EQ(f.covariance(), c);
}

TEST(PoseFilter, TheMahalanobisDistanceOfAPointIsItsOffsetOverTheSigma) {
  PoseFilterParams p = params();
  PoseFilter f(p);
  f.reset(0.0);
  // At the start only the floor: 2 sigma away along x is a squared distance of 4.
  EXPECT_NEAR(f.position_distance2({2 * 0.05, 0.0}), 4.0, 1e-12);
  EXPECT_NEAR(f.position_distance2({0.0, -0.05}), 1.0, 1e-12);
}

TEST(SidewaysLoads, AMomentsKinkIsAPointLoadAndAStraightMomentNone) {
  // Stations 0.1 m apart on x, every joint's axis vertical; a bending moment 3 N x (s - 0.4 m)
  // beyond 0.4 m: the shear jumps by 3 N at the station at 0.4 m, nowhere else.
  std::vector<Eigen::Vector3d> points, axes;
  std::vector<double> effort;
  for (int i = 0; i < 9; ++i) {
    points.emplace_back(0.1 * i, 0.0, 0.0);
    axes.emplace_back(0.0, 0.0, 1.0);
    effort.push_back(3.0 * std::max(0.0, 0.1 * i - 0.4));
  }
  std::vector<double> loads = sideways_loads(points, axes, effort);
  for (int i = 1; i < 8; ++i) EXPECT_NEAR(loads[static_cast<std::size_t>(i)], i == 4 ? 3.0 : 0.0, 1e-9) << i;
  // Every other joint's axis horizontal (a dorsal joint): its torque is no ground-plane moment,
  // and its link takes the load of the nearest vertical joint.
  for (int i = 1; i < 9; i += 2) {
    axes[static_cast<std::size_t>(i)] = Eigen::Vector3d::UnitY();
    effort[static_cast<std::size_t>(i)] = 100.0;
  }
  loads = sideways_loads(points, axes, effort);
  EXPECT_NEAR(loads[4], 3.0, 1e-9);
  EXPECT_NEAR(loads[2], 0.0, 1e-9);
  EXPECT_NEAR(loads[6], 0.0, 1e-9);
  // Sizes that do not fit: no load.
  EXPECT_EQ(sideways_loads(points, axes, {1.0}), std::vector<double>(points.size(), 0.0));
}

TEST(OdometryModelNames, AreTheParametersChoices) {
  EXPECT_EQ(to_string(OdometryModel::kFrictionBalance), "friction_balance");
  EXPECT_EQ(to_string(OdometryModel::kHeldSlide), "held_slide");
  EXPECT_EQ(to_string(OdometryModel::kHeldStance), "held_stance");
  EXPECT_EQ(to_string(OdometryModel::kContactTrack), "contact_track");
}
