// The simulator core: rest, friction, determinism, sensing, commands, terrain.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "sim_test_support.hpp"
#include "snake_dc/control/directional_compliance_controller.hpp"
#include "snake_dc/modules/module_faults.hpp"

using namespace snake_dc;
using namespace snake_dc::test;

namespace {

// Open-loop serpenoid for `seconds`; returns the geometric centre's displacement.
Eigen::Vector3d run_serpenoid(sim::SnakeSimulator& s, double seconds) {
  control::ControllerParams cp;
  cp.strategy = control::Strategy::kNominal;
  control::DirectionalComplianceController c(cp);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(16);
  auto commands = hold_all(16);
  const auto start = s.body().geometric_center;
  const auto steps = static_cast<long>(seconds / 0.001);
  for (long k = 0; k < steps; ++k) {
    if (k % 5 == 0) {
      c.step(s.time(), zero, zero);
      for (int i = 0; i < 16; ++i) commands[static_cast<std::size_t>(i)].position = c.setpoints()[i];
      s.apply_commands(commands);
    }
    s.step();
  }
  return s.body().geometric_center - start;
}

}  // namespace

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

namespace {

/// The experiments' robot: the published body with the real joints' springs (rests without
/// the stiff actuator's flutter in 3D).
sim::SimParams robot_params() {
  auto params = sim_params();
  params.robot_urdf = source("config/robots/sea_snake_published.urdf");
  params.actuator.spring_stiffness = 8.0;
  params.actuator.position_gain = 5.0 * 8.0 / 3.0;
  return params;
}

/// 3D flat ground with one peg of `height` m at (-0.5, y): beside the straight start body
/// (head at the origin, heading 0, the body along -x).
sim::WorldConfig one_peg_3d(double y, double height) {
  sim::WorldConfig w = shipped_world("flat_board_3d");
  w.terrain = sim::Terrain::kPegArray;
  w.pegs.random = false;
  w.pegs.radius = 0.02;
  w.pegs.height = height;
  w.pegs.spacing = 1.0;
  w.pegs.region = {-0.5, -0.45, y, y + 0.01};
  w.start.clearance = 0.005;
  return w;
}

/// Pushes every link of `s` with `force` for `steps` physics steps, holding the joints straight;
/// returns the largest clearance of link `watch` seen.
double push_all(sim::SnakeSimulator& s, const Eigen::Vector3d& force, int steps, int watch) {
  double highest = 0.0;
  for (int k = 0; k < steps; ++k) {
    if (k % 100 == 0) s.apply_commands(hold_all(16));
    for (int i = 0; i < 17; ++i) s.push(i, force);
    s.step();
    highest = std::max(highest, s.link_clearances()[static_cast<std::size_t>(watch)]);
  }
  return highest;
}

bool touches(const sim::SnakeSimulator& s, const std::string& what) {
  const auto pairs = s.contact_pairs();
  return std::any_of(pairs.begin(), pairs.end(),
                     [&](const std::string& p) { return p.find(what) != std::string::npos; });
}

}  // namespace

TEST(Simulator, ThreeDimensionalPegBoardBodyRestsOnTheGroundAmongThePegs) {
  // The 3D peg board: the start body lies on the ground clear of the pegs, on its 34 end spheres
  // alone, and nothing moves (as on open ground: M g / (34 k) deep).
  const auto params = robot_params();
  sim::SnakeSimulator s(shipped_world("experiment_peg_board_3d"), params);
  ASSERT_FALSE(s.planar());
  EXPECT_GT(s.obstacles().size(), 2000u);
  s.apply_commands(hold_all(16));
  for (int k = 0; k < 3000; ++k) {
    if (k % 100 == 0) s.apply_commands(hold_all(16));
    s.step();
  }
  EXPECT_LT(s.kinetic_energy(), 1e-8);
  EXPECT_EQ(s.contact_count(), 2u * 17u);
  EXPECT_FALSE(touches(s, "peg_"));
  const double sink = 3.657 * 9.81 / (34 * params.contact_stiffness);
  EXPECT_NEAR(s.body().geometric_center.z(), 0.0255 - sink, 0.02 * sink);
  for (double c : s.link_clearances()) EXPECT_LT(c, 0.0);  // every link sunk by its weight
}

TEST(Simulator, ThreeDimensionalPegSideStopsTheBodyPushedAgainstIt) {
  // A tall peg 1.45 cm beside the body's middle (axis 6 cm from the body axis: 2 + 2.55 cm of
  // radii and the gap). Pushed sideways at twice its sliding friction for 1 s, the body alone
  // would slide ~1.5 m (0.5 (2 - 1) mu g t^2); with the peg its link beside the peg stops at the
  // peg, pressing into it, and the body swings round it.
  const Eigen::Vector3d push(0, 2 * 0.3 * 0.215 * 9.81, 0);
  const int beside = 8;  // link 8's body spans x = -0.51..-0.58 at the start
  sim::SnakeSimulator free_body(one_peg_3d(5.0, 0.15), robot_params());  // the peg far away
  push_all(free_body, push, 1000, beside);
  EXPECT_GT(free_body.body().link_positions[beside].y(), 0.5);
  sim::SnakeSimulator s(one_peg_3d(0.06, 0.15), robot_params());
  push_all(s, push, 1000, beside);
  EXPECT_TRUE(touches(s, "peg_0"));
  // Its axis no nearer the peg's than the two radii less a few mm of contact depth.
  const Eigen::Vector3d p = s.body().link_positions[beside];
  EXPECT_LT(p.y(), 0.06 - 0.02 - 0.0255 + 0.003);
}

TEST(Simulator, ThreeDimensionalBodyPushedOverALowPegRidesUpOnIt) {
  // A peg 1 cm tall (below the body's 2.55 cm radius): pushed sideways at it, the links meeting
  // it climb its rim (the contact normal tilts up) and pass over it, off the ground meanwhile.
  const Eigen::Vector3d push(0, 3 * 0.3 * 0.215 * 9.81, 0);
  sim::SnakeSimulator s(one_peg_3d(0.06, 0.01), robot_params());
  const double highest = push_all(s, push, 1500, 8);
  EXPECT_GT(highest, 0.005);                                        // lifted: the trials' kLiftHeight
  EXPECT_GT(s.body().link_positions[8].y(), 0.06 + 0.02 + 0.0255);  // past it
}

TEST(Simulator, SameSeedSameCommandsSamePegBoard3dTrajectoryBitForBit) {
  const auto world = shipped_world("experiment_peg_board_3d");
  sim::SnakeSimulator a(world, robot_params()), b(world, robot_params());
  const auto da = run_serpenoid(a, 5.0);
  const auto db = run_serpenoid(b, 5.0);
  EXPECT_EQ(da.x(), db.x());
  EXPECT_EQ(da.z(), db.z());
  EXPECT_EQ(a.joint_positions(), b.joint_positions());
  EXPECT_EQ(a.contact_pairs(), b.contact_pairs());
}

TEST(Simulator, TorqueSensingOffsetDriftAndQuantumAreWhatTheSensorAdds) {
  // The sensed deflection against the true one (motor - output, in feedback too): a zero offset
  // per module (drawn once from the noise seed), a drift with the winding's temperature above
  // 25 deg C (the modules start at 30), and a quantum on the sum. No white noise here.
  auto p = sim_params();
  p.noise_seed = 3;
  const double k = p.actuator.spring_stiffness;
  auto sensed_error = [&](const sim::SimParams& q, std::vector<double>& temperature) {
    sim::SnakeSimulator s(shipped_world("flat"), q);
    s.apply_commands(hold_all(16, 0.2));
    for (int i = 0; i < 500; ++i) s.step();
    modules::FeedbackFrame f;
    s.sample_feedback(f);
    std::vector<double> error;
    temperature.clear();
    for (const auto& m : f.modules) {
      error.push_back(k * (m.spring_deflection - (m.motor_angle - m.output_angle)));
      temperature.push_back(m.temperature);
    }
    return error;
  };
  std::vector<double> t;
  for (double e : sensed_error(p, t)) EXPECT_NEAR(e, 0.0, 1e-12);  // ideal
  auto offset = p;
  offset.torque_offset = 0.1;
  const auto a = sensed_error(offset, t), b = sensed_error(offset, t);
  EXPECT_EQ(a, b);  // the same seed, the same offsets
  EXPECT_NE(a[0], a[2]);
  double sum2 = 0;
  for (double e : a) sum2 += e * e;
  EXPECT_GT(std::sqrt(sum2 / 16), 0.03);  // about 0.1 N·m each
  EXPECT_LT(std::sqrt(sum2 / 16), 0.3);
  auto drift = p;
  drift.torque_thermal_drift = 0.01;
  const auto d = sensed_error(drift, t);
  for (std::size_t i = 0; i < d.size(); ++i) EXPECT_NEAR(d[i], 0.01 * (t[i] - 25.0), 1e-12);
  auto quantum = p;
  quantum.torque_resolution = 0.02;
  sim::SnakeSimulator s(shipped_world("flat"), quantum);
  s.apply_commands(hold_all(16, 0.2));
  for (int i = 0; i < 500; ++i) s.step();
  modules::FeedbackFrame f;
  s.sample_feedback(f);
  for (const auto& m : f.modules) {
    const double steps = k * m.spring_deflection / 0.02;
    EXPECT_NEAR(steps, std::round(steps), 1e-9);
    EXPECT_LE(std::abs(k * (m.spring_deflection - (m.motor_angle - m.output_angle))), 0.01 + 1e-12);
  }
}

TEST(Simulator, TorqueSensingHysteresisHoldsTheReadingInsideItsBand) {
  // A play band of 0.2 N·m: while the true torque moves less than 0.1 N·m from the reading, the
  // reading stays; beyond, it trails the true torque by 0.1 N·m.
  auto p = sim_params();
  p.torque_hysteresis = 0.2;
  const double k = p.actuator.spring_stiffness;
  sim::SnakeSimulator s(shipped_world("flat"), p);
  modules::FeedbackFrame f;
  double last = 0.0;
  bool held = false, trailed = false;
  for (int i = 0; i < 600; ++i) {
    if (i % 100 == 0) s.apply_commands(hold_all(16, i < 300 ? 0.3 : 0.0));
    s.step();
    s.sample_feedback(f);
    const auto& m = f.modules[0];
    const double truth = k * (m.motor_angle - m.output_angle), reading = k * m.spring_deflection;
    if (std::abs(truth - last) <= 0.1) {
      EXPECT_EQ(reading, last);
      held = true;
    } else {
      EXPECT_NEAR(std::abs(truth - reading), 0.1, 1e-9);
      trailed = true;
    }
    last = reading;
  }
  EXPECT_TRUE(held);
  EXPECT_TRUE(trailed);
}

TEST(Simulator, JointSpeedStaysWithinTheMotorLimit) {
  // The SEA Snake's 2.2089 rad/s at the motor: a set point stepped 1 rad away makes the joint
  // travel at the limit (the spring lets the output overshoot it briefly by what it stores).
  auto p = robot_params();
  p.actuator.max_velocity = 2.2089;
  sim::SnakeSimulator s(shipped_world("flat"), p);
  modules::FeedbackFrame f;
  double fastest_output = 0.0;
  s.apply_commands(hold_all(16, 1.0));
  for (int i = 0; i < 1000; ++i) {
    s.step();
    s.sample_feedback(f);
    fastest_output = std::max(fastest_output, std::abs(f.modules[0].velocity));
  }
  EXPECT_GT(fastest_output, 1.5);
  EXPECT_LT(fastest_output, 2.2089 * 1.5);
  // Half a second at 2.2089 rad/s covers 1.1 rad: the joint is near its set point by then, and
  // not at 0.1 s (0.22 rad at most).
  sim::SnakeSimulator t(shipped_world("flat"), p);
  t.apply_commands(hold_all(16, 1.0));
  for (int i = 0; i < 100; ++i) t.step();
  EXPECT_LT(t.joint_positions()[0], 2.2089 * 0.1 + 0.02);
  auto unlimited = robot_params();
  sim::SnakeSimulator u(shipped_world("flat"), unlimited);
  u.apply_commands(hold_all(16, 1.0));
  for (int i = 0; i < 100; ++i) u.step();
  EXPECT_GT(u.joint_positions()[0], 2.2089 * 0.1 + 0.05);  // without the limit it is faster
}
