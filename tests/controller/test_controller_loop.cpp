// ControllerLoop: the per-step logic the controller component and the in-process trial share.
// Counts heap allocations with a replaced global operator new: a step with a Traverse goal
// running must make none.
#include "snake_dc/controller/controller_loop.hpp"

#include <gtest/gtest.h>

#include "../helpers/allocation_counter.hpp"

#include <cmath>

#include "snake_dc/controller/traverse_goal.hpp"

using snake_dc::test::allocations;

using namespace snake_dc;
using controller::ControllerLoop;
using controller::Plane;

namespace {

controller::ControllerSetup setup(std::vector<std::string> overrides) {
  return controller::controller_setup_from(
      runtime::Parameters::load(controller::declare_controller_parameters(), {}, "/snake/controller", overrides));
}

struct JointState {
  std::vector<double> q = std::vector<double>(16, 0.0), effort = std::vector<double>(16, 0.0);
};

std::optional<double> take(ControllerLoop& loop, double stamp, const JointState& js, bool any_jump = false) {
  return loop.take_joint_state(stamp, js.q.data(), js.q.size(), js.effort.data(), js.effort.size(), any_jump);
}

}  // namespace

TEST(ControllerLoop, TheGaitClockStartsAtTheFirstStampAndRefusesPastFarFutureAndMalformedStates) {
  ControllerLoop loop(setup({"friction_calibration:=none"}));
  JointState js;
  ASSERT_EQ(take(loop, 100.0, js), 0.0);  // the first state: any stamp, the gait clock at 0
  ASSERT_EQ(loop.update(0.0, js.q.data(), js.effort.data()), controller::StepStatus::kOk);
  EXPECT_EQ(take(loop, 100.5, js), 0.5);
  EXPECT_FALSE(take(loop, 99.9, js));            // earlier than the last step
  EXPECT_FALSE(take(loop, 101.0 + 1e-6, js));    // beyond max_stamp_step (1 s) ahead
  EXPECT_EQ(take(loop, 150.0, js, true), 50.0);  // after a hold any jump is taken
  JointState nan = js;
  nan.effort[3] = std::nan("");
  EXPECT_FALSE(take(loop, 100.2, nan));
  EXPECT_FALSE(loop.take_joint_state(100.2, js.q.data(), 15, js.effort.data(), 16, false));
  // An activation resumes the clock where it stopped (the last step at gait time 0).
  loop.resync();
  EXPECT_EQ(take(loop, 500.0, js), 0.0);
}

TEST(ControllerLoop, ACommandStartsTeleopAGaitCommandEndsItAndRefusalsAndClampsAreCounted) {
  ControllerLoop loop(setup({"friction_calibration:=none", "gait:=paper_undulation"}));
  JointState js;
  ASSERT_TRUE(take(loop, 0.0, js));
  EXPECT_EQ(loop.teleop(), nullptr);
  EXPECT_EQ(loop.take_teleop_command({0.5, 0.0, 0.0}).clamped, true);  // teleop_twist_keyboard's default
  ASSERT_NE(loop.teleop(), nullptr);
  EXPECT_EQ(loop.clamped_commands(), 1u);
  EXPECT_EQ(loop.take_teleop_command({std::nan(""), 0.0, 0.0}).refused, "a non-finite velocity");
  EXPECT_EQ(loop.rejected_commands(), 1u);
  for (int k = 0; k < 100; ++k)
    ASSERT_EQ(loop.update(0.01 * k, js.q.data(), js.effort.data()), controller::StepStatus::kOk);
  EXPECT_EQ(loop.teleop()->motion(), controller::TeleopMotion::kForward);
  const controller::GaitParams lateral = loop.core().params().lateral.gait;
  EXPECT_EQ(loop.apply_gait_command(std::nullopt, lateral, loop.core().params().dorsal.gait), "");
  EXPECT_EQ(loop.teleop(), nullptr);
  EXPECT_EQ(loop.gait_name(), "");
  controller::GaitParams bad = lateral;
  bad.temporal_frequency = std::nan("");
  EXPECT_NE(loop.apply_gait_command(std::nullopt, bad, loop.core().params().dorsal.gait), "");
  EXPECT_EQ(loop.core().params().lateral.gait, lateral);  // refused whole: nothing changed
}

TEST(ControllerLoop, AStepWithATraverseGoalRunningDoesNotAllocate) {
  const controller::ControllerSetup s = setup({"friction_calibration:=none", "gait:=paper_undulation"});
  ControllerLoop loop(s);
  controller::TraverseRequest request;
  request.target = {5.0, 1.0};  // far: the goal runs throughout
  controller::TraverseGoal goal(request, s.settings.traverse, s.settings.teleop, controller::PlanarPose{});
  JointState js;
  auto step = [&](int k) {
    const double t = 0.01 * k;
    for (std::size_t i = 0; i < 16; ++i) js.effort[i] = 0.5 * std::sin(t + static_cast<double>(i));
    const controller::PlanarPose pose{t, {0.001 * k, 0.0}, 0.0, 0.001 * k};
    const controller::TraverseGoal::Step g = goal.update(pose);
    EXPECT_EQ(g.outcome, controller::TraverseOutcome::kRunning);
    const std::optional<double> gait_time = take(loop, t, js);
    ASSERT_TRUE(gait_time);
    (void)loop.region_modes(Plane::kLateral);
    ASSERT_EQ(loop.update(*gait_time, js.q.data(), js.effort.data(), g.command), controller::StepStatus::kOk);
  };
  // The first command makes the teleop; by 10 s the goal's jam window (5 s of poses) is full.
  for (int k = 0; k < 1000; ++k) step(k);
  const long before = allocations();
  for (int k = 1000; k < 4000; ++k) step(k);  // 30 s more: the teleop steers, gaits change, windows come and go
  EXPECT_EQ(allocations(), before);
  EXPECT_EQ(loop.rejected_commands(), 0u);
  EXPECT_EQ(loop.teleop()->motion(), controller::TeleopMotion::kForward);
}
