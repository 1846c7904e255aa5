// Counts heap allocations with a replaced global operator new: step() must make none.
#include <gtest/gtest.h>

#include "../helpers/allocation_counter.hpp"

#include "snake_dc/controller/body_odometry.hpp"
#include "snake_dc/controller/directional_compliance_controller.hpp"

using snake_dc::test::allocations;

using namespace snake_dc::controller;

TEST(StepAllocation, CounterSeesAllocations) {
  const long before = allocations();
  auto* v = new Eigen::VectorXd(100);
  delete v;
  EXPECT_GT(allocations(), before);  // the counter itself works
}

TEST(StepAllocation, StepDoesNotAllocate) {
  ControllerParams params;
  params.planar = false;
  params.dorsal.gait.amplitude = 0.0;
  DirectionalComplianceController c(params);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(16), tau(16);
  const long before = allocations();
  for (int k = 0; k < 20000; ++k) {  // 100 s: windows are born and discarded many times
    for (int i = 0; i < 16; ++i) tau[i] = 0.5 * std::sin(0.01 * k + i);
    c.step(k * params.control_period, q, tau);
  }
  c.begin_friction_calibration();
  for (int k = 20000; k < 21000; ++k) c.step(k * params.control_period, q, tau);
  EXPECT_EQ(allocations(), before);
}

namespace {
/// A 16-module chain of alternating axes, 6.4 cm apart (the SEA Snake's, built here: this
/// executable links the control core only).
snake_dc::geometry::ChainModel chain() {
  snake_dc::geometry::ChainModel c;
  for (int i = 0; i < 16; ++i) {
    c.joint_origins.emplace_back(i == 0 ? 0.0 : 0.0639, 0.0, 0.0);
    c.axes.push_back(i % 2 == 0 ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitZ());
    c.module_centres.emplace_back(0.03, 0.0, 0.0);
  }
  return c;
}
}  // namespace

// The odometry (both motion models, the pose filter) in the controller's loop: no allocation
// after its first sample sized its storage.
TEST(StepAllocation, OdometryUpdateDoesNotAllocate) {
  for (const auto model : {OdometryModel::kFrictionBalance, OdometryModel::kHeldSlide, OdometryModel::kHeldStance,
                           OdometryModel::kContactTrack}) {
    OdometryParams params;
    params.model = model;
    BodyOdometry odometry(chain(), params);
    std::vector<double> q(16, 0.0), effort(16, 0.0);
    const std::vector<std::array<double, 4>> orientations(16, {0.0, 0.0, 0.0, 1.0});
    auto sample = [&](int k) {
      for (int i = 0; i < 16; ++i) {
        q[static_cast<std::size_t>(i)] = 0.5 * std::sin(0.01 * k - 0.6 * i);
        effort[static_cast<std::size_t>(i)] = 3.0 * std::sin(0.02 * k + i);
      }
      return odometry.update(0.005 * k, q, orientations, effort);
    };
    ASSERT_TRUE(sample(0));
    ASSERT_TRUE(sample(1));
    const long before = allocations();
    for (int k = 2; k < 2000; ++k) sample(k);
    EXPECT_EQ(allocations(), before) << to_string(model);
  }
}
