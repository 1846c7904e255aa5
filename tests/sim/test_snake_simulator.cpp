// The simulator core: rest, friction, determinism, sensing, commands, terrain.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "sim_test_support.hpp"
#include "snake_dc/controller/directional_compliance_controller.hpp"
#include "snake_dc/modules/module_faults.hpp"

using namespace snake_dc;
using namespace snake_dc::test;

TEST(Simulator, StraightSnakeAtRestStaysAtRest) {
  sim::SnakeSimulator s(shipped_world("flat"), sim_params());
  ASSERT_EQ(s.module_count(), 16);
  const auto start = s.body().geometric_center;
  s.apply_commands(hold_all(16));
  double max_energy = 0.0;
  for (int k = 0; k < 3000; ++k) {
    s.step();
    max_energy = std::max(max_energy, s.kinetic_energy());
  }
  EXPECT_LT((s.body().geometric_center - start).norm(), 1e-6);
  EXPECT_LT(max_energy, 1e-9);
  EXPECT_EQ(s.contact_count(), 0u);
}

TEST(Simulator, PushBelowStaticFrictionDoesNotSlideAboveDoes) {
  // Push every body along the body axis with alpha * mu * m_i * g: the snake slides only for alpha > 1.
  const double mu = shipped_world("flat").ground_friction, g = 9.81;
  const double masses[17] = {0.10,  0.205, 0.205, 0.205, 0.205, 0.205, 0.205, 0.205, 0.205,
                             0.205, 0.205, 0.205, 0.205, 0.205, 0.205, 0.205, 0.205};
  for (double alpha : {0.8, 1.2}) {
    sim::SnakeSimulator s(shipped_world("flat"), sim_params());
    s.apply_commands(hold_all(16));
    const auto start = s.body().geometric_center;
    for (int k = 0; k < 1000; ++k) {
      for (int i = 0; i < 17; ++i) s.push(i, Eigen::Vector3d(alpha * mu * masses[i] * g, 0, 0));
      s.step();
    }
    const double moved = (s.body().geometric_center - start).norm();
    if (alpha < 1.0) {
      EXPECT_LT(moved, 1e-3) << "below mu m g: only the stiction anchors stretch";
    } else {
      // a = (alpha - 1) mu g -> s = a t^2 / 2 after 1 s
      EXPECT_NEAR(moved, 0.5 * (alpha - 1.0) * mu * g, 0.1 * 0.5 * (alpha - 1.0) * mu * g);
    }
  }
}

TEST(Simulator, SameSeedSameCommandsSameTrajectoryBitForBit) {
  sim::SnakeSimulator a(shipped_world("peg_array"), sim_params()), b(shipped_world("peg_array"), sim_params());
  const auto da = run_serpenoid(a, 3.0);
  const auto db = run_serpenoid(b, 3.0);
  EXPECT_EQ(da.x(), db.x());
  EXPECT_EQ(da.y(), db.y());
  EXPECT_EQ(a.joint_positions(), b.joint_positions());
  modules::FeedbackFrame fa, fb;
  a.sample_feedback(fa);
  b.sample_feedback(fb);
  for (std::size_t i = 0; i < fa.modules.size(); ++i)
    EXPECT_EQ(fa.modules[i].spring_deflection, fb.modules[i].spring_deflection);
}

TEST(Simulator, ReadingFeedbackAgainAtTheSameStepGivesTheSameSampleAndDrawsNoNoise) {
  // A paused or re-sending lockstep simulator is read more often than it steps: the sensor sample
  // belongs to the step, so the run cannot depend on how often it was read.
  auto p = sim_params();
  p.angle_noise = 0.01;
  p.torque_noise = 0.1;
  p.noise_seed = 5;
  sim::SnakeSimulator once(shipped_world("flat"), p), often(shipped_world("flat"), p);
  modules::FeedbackFrame a, b, c;
  for (int k = 0; k < 20; ++k) {
    once.sample_feedback(a);
    often.sample_feedback(b);
    often.sample_feedback(c);
    ASSERT_EQ(b.modules[3].output_angle, c.modules[3].output_angle);
    ASSERT_EQ(a.modules[3].output_angle, b.modules[3].output_angle);  // the extra read drew nothing
    ASSERT_EQ(a.modules[5].spring_deflection, b.modules[5].spring_deflection);
    once.step();
    often.step();
  }
  once.sample_feedback(a);
  often.sample_feedback(b);
  EXPECT_NE(a.modules[3].output_angle, c.modules[3].output_angle);  // a new step is a new sample
}

TEST(Simulator, OpenLoopSerpenoidInPegArrayMovesForward) {
  sim::SnakeSimulator s(shipped_world("peg_array"), sim_params());
  const double heading = s.start().heading;
  const auto d = run_serpenoid(s, 20.0);
  const double forward = d.x() * std::cos(heading) + d.y() * std::sin(heading);
  EXPECT_GT(forward, 0.05) << "displacement " << d.transpose();
}

TEST(Simulator, SerpenoidDirectionFollowsFrictionAnisotropy) {
  // Slender-body result (Hu et al., PNAS 2009): with friction higher across the body than along
  // it, a head-to-tail wave drives the snake head first; with isotropic friction it slithers
  // backward.
  auto flat = shipped_world("flat");
  ASSERT_GT(flat.lateral_friction, flat.ground_friction);
  sim::SnakeSimulator anisotropic(flat, sim_params());
  EXPECT_GT(run_serpenoid(anisotropic, 10.0).x(), 0.3);  // heading 0: +x is head first
  flat.lateral_friction = flat.ground_friction = 0.3;
  sim::SnakeSimulator isotropic(flat, sim_params());
  EXPECT_LT(run_serpenoid(isotropic, 10.0).x(), -0.1);
}

TEST(Simulator, ThreeDimensionalGroundHasTheSameAnisotropy) {
  // The rock-pile physics (3D contacts, free root) on open ground: the skin's anisotropic
  // friction makes the same wave go head first, isotropic friction takes it backward, as in the
  // planar model above.
  auto open_ground = shipped_world("rock_pile");
  open_ground.rocks.count = 0;
  open_ground.ground_friction = 0.1;
  open_ground.lateral_friction = 0.3;
  sim::SnakeSimulator anisotropic(open_ground, sim_params());
  ASSERT_FALSE(anisotropic.planar());
  EXPECT_GT(run_serpenoid(anisotropic, 10.0).x(), 0.3);
  open_ground.lateral_friction = open_ground.ground_friction = 0.3;
  sim::SnakeSimulator isotropic(open_ground, sim_params());
  EXPECT_LT(run_serpenoid(isotropic, 10.0).x(), -0.05);
}

namespace {

/// The rock-pile physics (free root, 3D contacts) on open ground.
sim::WorldConfig open_ground_3d() {
  auto w = shipped_world("rock_pile");
  w.rocks.count = 0;
  return w;
}

}  // namespace

TEST(Simulator, ThreeDimensionalBodyRestsOnTheGroundAtItsWeightOverTheContactStiffness) {
  // A straight body at rest on its 2 x 17 end spheres: together they carry its weight, so the
  // mean depth is M g / (34 k), and the geometric centre (the mean of the body centres, each
  // midway between its end spheres) is that far below the radius. Nothing moves. The
  // experiments' robot (published body, 8 N·m/rad springs): with the stiff default actuator
  // the head's lateral joint flutters at 500 Hz in 3D (1.5 mrad, with either contact model:
  // docs/performance.md).
  auto params = sim_params();
  params.robot_urdf = source("config/robots/sea_snake_published.urdf");
  params.actuator.spring_stiffness = 8.0;
  params.actuator.position_gain = 5.0 * 8.0 / 3.0;
  sim::SnakeSimulator s(open_ground_3d(), params);
  s.apply_commands(hold_all(16));
  for (int k = 0; k < 3000; ++k) s.step();
  EXPECT_LT(s.kinetic_energy(), 1e-8);
  EXPECT_EQ(s.contact_count(), 2u * 17u);
  const double mass = 3.657;  // robots/sea_snake_published.urdf: the published total
  const double sink = mass * 9.81 / (34 * params.contact_stiffness);
  EXPECT_NEAR(s.body().geometric_center.z(), 0.0255 - sink, 0.02 * sink);
}

TEST(Simulator, ThreeDimensionalBodyComesToRestOnTheRockPile) {
  // The contacts' spring and damper are explicit: outside their stable window a body lying on
  // rocks chatters (kinetic energy ~1e-3 J at 1.5e5 N/m with 150 N·s/m, or 1e5 with 50) instead
  // of resting (1e-7 J with the defaults). Four jittered drops onto the experiments' pile, the
  // experiments' robot holding a bent shape.
  auto params = sim_params();
  params.robot_urdf = source("config/robots/sea_snake_published.urdf");
  params.actuator.spring_stiffness = 8.0;
  params.actuator.position_gain = 5.0 * 8.0 / 3.0;
  params.pose_jitter = 0.05;
  auto hold = hold_all(16);
  for (std::size_t i = 0; i < hold.size(); ++i) hold[i].position = 0.3 * std::sin(static_cast<double>(i));
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    params.noise_seed = seed;
    sim::SnakeSimulator s(shipped_world("experiment_rock_pile"), params);
    double most = 0.0;
    for (int k = 0; k < 4000; ++k) {
      if (k % 100 == 0) s.apply_commands(hold);  // within the command lifetime
      s.step();
      if (k >= 3000) most = std::max(most, s.kinetic_energy());
    }
    EXPECT_LT(most, 1e-5) << "drop " << seed;
    EXPECT_GT(s.contact_count(), 0u);
  }
}

TEST(Simulator, ThreeDimensionalPushBelowStaticFrictionDoesNotSlideAboveDoes) {
  // As in the planar world: along the body, alpha * mu * m g on every body slides only for alpha > 1.
  const auto world = open_ground_3d();
  const double mu = world.ground_friction, g = 9.81;
  for (double alpha : {0.8, 1.2}) {
    sim::SnakeSimulator s(world, sim_params());
    s.apply_commands(hold_all(16));
    for (int k = 0; k < 1000; ++k) s.step();  // settle from the drop
    const auto start = s.body().geometric_center;
    const double heading = s.start().heading;
    const Eigen::Vector3d along(std::cos(heading), std::sin(heading), 0);
    for (int k = 0; k < 1000; ++k) {
      for (int i = 0; i < 17; ++i) s.push(i, alpha * mu * (i == 0 ? 0.10 : 0.205) * g * along);
      s.step();
    }
    const double moved = (s.body().geometric_center - start).head<2>().norm();
    if (alpha < 1.0) {
      EXPECT_LT(moved, 1e-3) << "below mu m g: only the stiction anchors stretch";
    } else {
      EXPECT_NEAR(moved, 0.5 * (alpha - 1.0) * mu * g, 0.1 * 0.5 * (alpha - 1.0) * mu * g);
    }
  }
}

TEST(Simulator, ThreeDimensionalSelfContactsAreCountedWhenTheBodyCoils) {
  sim::SnakeSimulator s(open_ground_3d(), sim_params());
  auto coil = hold_all(16);
  for (std::size_t i = 0; i < coil.size(); i += 2) coil[i].position = 1.5;  // the lateral joints
  s.apply_commands(coil);
  std::size_t most = 0;
  for (int k = 0; k < 3000; ++k) {
    s.step();
    ASSERT_LE(s.self_contact_count(), s.contact_count());
    most = std::max(most, s.self_contact_count());
  }
  EXPECT_GT(most, 0u);
  EXPECT_LT(s.kinetic_energy(), 1e-3);  // coiled and resting, not pushed apart or through
}

TEST(Simulator, SameSeedSameCommandsSameRockPileTrajectoryBitForBit) {
  sim::SnakeSimulator a(shipped_world("rock_pile"), sim_params()), b(shipped_world("rock_pile"), sim_params());
  const auto da = run_serpenoid(a, 3.0);
  const auto db = run_serpenoid(b, 3.0);
  EXPECT_EQ(da.x(), db.x());
  EXPECT_EQ(da.z(), db.z());
  EXPECT_EQ(a.joint_positions(), b.joint_positions());
  EXPECT_EQ(a.contact_pairs(), b.contact_pairs());
}

TEST(Simulator, SelfContactsAreCountedWhenTheBodyCoils) {
  sim::SnakeSimulator s(shipped_world("flat"), sim_params());
  std::size_t most = s.self_contact_count();
  EXPECT_EQ(most, 0u);                  // straight
  s.apply_commands(hold_all(16, 1.5));  // every joint to 1.5 rad the same way: the body coils
  for (int k = 0; k < 3000; ++k) {
    s.step();
    ASSERT_LE(s.self_contact_count(), s.contact_count());  // a subset of the step's contacts
    most = std::max(most, s.self_contact_count());
  }
  EXPECT_GT(most, 0u);
}

TEST(Simulator, FeedbackTorqueIsStiffnessTimesDeflectionAndFollowsCommands) {
  sim::SnakeSimulator s(shipped_world("flat"), sim_params());
  s.apply_commands(hold_all(16, 0.3));
  for (int k = 0; k < 2000; ++k) s.step();
  modules::FeedbackFrame f;
  s.sample_feedback(f);
  ASSERT_EQ(f.modules.size(), 16u);
  EXPECT_NEAR(f.modules[0].output_angle, 0.3, 0.02);  // lateral joints follow
  EXPECT_EQ(f.modules[1].output_angle, 0.0);          // dorsal joints welded in the planar world
  EXPECT_NEAR(f.modules[0].spring_deflection, f.modules[0].motor_angle - f.modules[0].output_angle, 1e-12);
  EXPECT_EQ(f.stamp_ns, 2000000000);
}

TEST(Simulator, InvalidCommandsAreRejectedAndTheModuleKeepsItsLast) {
  sim::SnakeSimulator s(shipped_world("flat"), sim_params());
  s.apply_commands(hold_all(16, 0.2));
  auto bad = hold_all(16, 0.2);
  bad[0].position = std::nan("");
  bad[2].velocity = INFINITY;
  bad[4].torque_limit = 0.0;
  bad[6].id = 99;
  EXPECT_EQ(s.apply_commands(bad), 4);
  EXPECT_EQ(s.rejected_commands(), 4u);
  for (int k = 0; k < 1000; ++k) s.step();
  EXPECT_NEAR(s.joint_positions()[0], 0.2, 0.02);  // kept the last valid set point
}

TEST(Simulator, RockPileIsThreeDimensional) {
  sim::SnakeSimulator s(shipped_world("rock_pile"), sim_params());
  EXPECT_FALSE(s.planar());
  for (int k = 0; k < 500; ++k) s.step();
  EXPECT_GT(s.contact_count(), 0u);  // resting on ground and rocks
}

TEST(Simulator, AModuleWithoutCommandsForItsLifetimeHoldsWhereItIsUntilOneComes) {
  sim::SimParams params = sim_params();
  params.command_lifetime = 0.05;
  sim::SnakeSimulator s(shipped_world("flat"), params);
  s.apply_commands(hold_all(16, 0.3));
  for (int k = 0; k < 50; ++k) s.step();  // exactly the lifetime: still following
  modules::FeedbackFrame f;
  s.sample_feedback(f);
  EXPECT_EQ(f.modules[0].fault_flags & modules::kFaultCommandExpired, 0u);
  EXPECT_EQ(s.expired_commands(), 0u);
  s.step();  // past it: every module (lateral joints; dorsal ones are welded) holds where it is
  const double held = s.joint_positions()[0];
  EXPECT_LT(held, 0.29);  // it had not reached its set point: holding is not following
  s.sample_feedback(f);
  EXPECT_NE(f.modules[0].fault_flags & modules::kFaultCommandExpired, 0u);
  EXPECT_EQ(s.expired_commands(), 8u);  // once per module per expiry, not per step
  for (int k = 0; k < 1000; ++k) s.step();
  EXPECT_NEAR(s.joint_positions()[0], held, 0.03);
  EXPECT_EQ(s.expired_commands(), 8u);
  s.sample_feedback(f);
  EXPECT_NE(f.modules[0].fault_flags & modules::kFaultCommandExpired, 0u);  // reported while it lasts
  // A new command ends it.
  s.apply_commands(hold_all(16, 0.3));
  s.step();
  s.sample_feedback(f);
  EXPECT_EQ(f.modules[0].fault_flags & modules::kFaultCommandExpired, 0u);
}
