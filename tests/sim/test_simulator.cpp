#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <fstream>

#include "../helpers/test_support.hpp"
#include "snake_dc/control/directional_compliance_controller.hpp"
#include "snake_dc/sim/snake_simulator.hpp"

using namespace snake_dc;
using snake_dc::test::source;

namespace {

sim::SimParams params() {
  sim::SimParams p;
  p.robot_urdf = source("config/robots/sea_snake.urdf");
  return p;
}

sim::WorldConfig world(const std::string& name) { return sim::load_world_config(source("config/worlds/" + name + ".yaml")); }

std::vector<modules::RawCommand> hold_all(int n, double q = 0.0) {
  std::vector<modules::RawCommand> c;
  for (int i = 0; i < n; ++i) c.push_back({static_cast<std::uint16_t>(i + 1), modules::ModuleMode::kPosition, q, 0.0, 7.0});
  return c;
}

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

std::string world_error(const std::string& text) {
  const std::string path = ::testing::TempDir() +
                           ::testing::UnitTest::GetInstance()->current_test_info()->name() + "_world.yaml";
  std::ofstream(path) << text;
  try {
    auto w = sim::load_world_config(path);
    sim::SnakeSimulator s(w, params());
  } catch (const std::exception& e) {
    const std::string what = e.what();
    return what.rfind(path, 0) == 0 ? what.substr(path.size()) : what;
  }
  return "";
}

}  // namespace

TEST(Simulator, StraightSnakeAtRestStaysAtRest) {
  sim::SnakeSimulator s(world("flat"), params());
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
  const double mu = world("flat").ground_friction, g = 9.81;
  const double masses[17] = {0.10, 0.205, 0.205, 0.205, 0.205, 0.205, 0.205, 0.205, 0.205,
                             0.205, 0.205, 0.205, 0.205, 0.205, 0.205, 0.205, 0.205};
  for (double alpha : {0.8, 1.2}) {
    sim::SnakeSimulator s(world("flat"), params());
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
  sim::SnakeSimulator a(world("peg_array"), params()), b(world("peg_array"), params());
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
  auto p = params();
  p.angle_noise = 0.01;
  p.torque_noise = 0.1;
  p.noise_seed = 5;
  sim::SnakeSimulator once(world("flat"), p), often(world("flat"), p);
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

TEST(WorldFiles, StartSeedDrawsAnotherPoseOverTheSameObstacles) {
  auto w = world("experiment_peg_array");
  w.start.seed = 11;
  sim::SnakeSimulator a(w, params());
  w.start.seed = 12;
  sim::SnakeSimulator b(w, params());
  w.start.seed = 11;
  sim::SnakeSimulator c(w, params());
  EXPECT_NE(a.start().heading, b.start().heading);
  EXPECT_EQ(a.start().heading, c.start().heading);
  ASSERT_EQ(a.obstacles().size(), b.obstacles().size());
  EXPECT_EQ(a.obstacles()[17].x, b.obstacles()[17].x);
  EXPECT_GE(a.start().x, -1.0);
  EXPECT_LE(a.start().x, 1.0);
}

TEST(Simulator, OpenLoopSerpenoidInPegArrayMovesForward) {
  sim::SnakeSimulator s(world("peg_array"), params());
  const double heading = s.start().heading;
  const auto d = run_serpenoid(s, 20.0);
  const double forward = d.x() * std::cos(heading) + d.y() * std::sin(heading);
  EXPECT_GT(forward, 0.05) << "displacement " << d.transpose();
}

TEST(Simulator, SerpenoidDirectionFollowsFrictionAnisotropy) {
  // Slender-body result (Hu et al., PNAS 2009): with friction higher across the body than along
  // it, a head-to-tail wave drives the snake head first; with isotropic friction it slithers
  // backward.
  auto flat = world("flat");
  ASSERT_GT(flat.lateral_friction, flat.ground_friction);
  sim::SnakeSimulator anisotropic(flat, params());
  EXPECT_GT(run_serpenoid(anisotropic, 10.0).x(), 0.3);  // heading 0: +x is head first
  flat.lateral_friction = flat.ground_friction = 0.3;
  sim::SnakeSimulator isotropic(flat, params());
  EXPECT_LT(run_serpenoid(isotropic, 10.0).x(), -0.1);
}

TEST(Simulator, ThreeDimensionalGroundHasTheSameAnisotropy) {
  // The rock-pile physics (DART contacts, free root) on open ground: the skin's anisotropic
  // friction makes the same wave go head first, isotropic friction takes it backward, as in the
  // planar model above.
  auto open_ground = world("rock_pile");
  open_ground.rocks.count = 0;
  open_ground.ground_friction = 0.1;
  open_ground.lateral_friction = 0.3;
  sim::SnakeSimulator anisotropic(open_ground, params());
  ASSERT_FALSE(anisotropic.planar());
  EXPECT_GT(run_serpenoid(anisotropic, 10.0).x(), 0.3);
  open_ground.lateral_friction = open_ground.ground_friction = 0.3;
  sim::SnakeSimulator isotropic(open_ground, params());
  EXPECT_LT(run_serpenoid(isotropic, 10.0).x(), -0.05);
}

TEST(Simulator, SelfContactsAreCountedWhenTheBodyCoils) {
  sim::SnakeSimulator s(world("flat"), params());
  std::size_t most = s.self_contact_count();
  EXPECT_EQ(most, 0u);  // straight
  s.apply_commands(hold_all(16, 1.5));  // every joint to 1.5 rad the same way: the body coils
  for (int k = 0; k < 3000; ++k) {
    s.step();
    ASSERT_LE(s.self_contact_count(), s.contact_count());  // a subset of the step's contacts
    most = std::max(most, s.self_contact_count());
  }
  EXPECT_GT(most, 0u);
}

TEST(Simulator, FeedbackTorqueIsStiffnessTimesDeflectionAndFollowsCommands) {
  sim::SnakeSimulator s(world("flat"), params());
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
  sim::SnakeSimulator s(world("flat"), params());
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
  sim::SnakeSimulator s(world("rock_pile"), params());
  EXPECT_FALSE(s.planar());
  for (int k = 0; k < 500; ++k) s.step();
  EXPECT_GT(s.contact_count(), 0u);  // resting on ground and rocks
}

TEST(WorldFiles, EachBadWorldFileIsRefusedWithItsOwnMessage) {
  EXPECT_EQ(world_error("world:\n  terrain: lava\n"), ":2: key 'world.terrain': expected one of flat, peg_array, rock_pile, got 'lava'");
  EXPECT_EQ(world_error("world:\n  terrian: flat\n"),
            ":2: unknown key 'world.terrian' (expected one of ground_friction, lateral_friction, name, "
            "obstacle_friction, pegs, rocks, seed, start, terrain)");
  EXPECT_EQ(world_error("world:\n  ground_friction: -1\n"), ":2: key 'world.ground_friction': expected a number in [0, 5], got '-1'");
  EXPECT_EQ(world_error("world:\n  pegs: {radius: wide}\n"), ":2: key 'pegs.radius': expected a number in [0.001, 1], got 'wide'");
  EXPECT_EQ(world_error("world:\n  pegs:\n    region: {x_min: 2, x_max: 1}\n"),
            ":3: key 'pegs.region': expected x_min < x_max and y_min < y_max");
  EXPECT_EQ(world_error("world:\n  pegs: {layout: grid, spacing: 0.03, radius: 0.02}\n"),
            ":2: key 'pegs.spacing': expected more than 2 x radius so pegs do not overlap");
  EXPECT_EQ(world_error("world: [1, 2\n").rfind(":2: YAML syntax error", 0), 0u);
  EXPECT_EQ(world_error("terrain: flat\n"), ": expected a top-level 'world:' map");
  EXPECT_EQ(world_error("world:\n  terrain: flat\n  ground_friction: 0.3\n  ground_friction: 0.6\n"),
            ":4: duplicate key 'world.ground_friction' (first at line 3)");
  EXPECT_EQ(world_error("world:\n  terrain: peg_array\n  pegs: {layout: grid, spacing: 0.3, region: {x_min: -0.3, x_max: 0.3, y_min: -0.3, y_max: 0.3}}\n"),
            "start pose (x 0.000000, y 0.000000, heading 0.000000) intersects the peg at (-0.300000, 0.000000): "
            "clearance -0.045500 m < 0.030000 m");
  try {
    sim::load_world_config("/nonexistent.yaml");
    FAIL();
  } catch (const sim::WorldConfigError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent.yaml: cannot open world file");
  }
}

#include "snake_dc/runtime/service.hpp"
#include "snake_dc/sim/simulator_component.hpp"
#include "snake_msgs/srv/ResetSimulationPubSubTypes.h"

TEST(SimulatorComponent, ResetRebuildsTheWorldWithoutRestarting) {
  using namespace snake_dc::runtime;
  const std::string ns = "/" + snake_dc::test::fresh("simreset");
  sim::SimulatorComponent component(LifecycleNode::Options{"sim", ns, {}, {"world_file:=worlds/peg_array.yaml", "mode:=realtime"}});
  ASSERT_EQ(component.trigger(Transition::kConfigure).callback_return, CallbackReturn::kSuccess) << component.last_error();
  ASSERT_EQ(component.trigger(Transition::kActivate).callback_return, CallbackReturn::kSuccess);
  ASSERT_TRUE(snake_dc::test::wait_until([&] { return component.sim_time() > 0.2; }));
  DdsParticipant client_participant(snake_dc::test::fresh("reset_client"));
  ServiceClient<snake_msgs::srv::ResetSimulation_RequestPubSubType, snake_msgs::srv::ResetSimulation_ResponsePubSubType>
      client(client_participant, ns + "/sim/reset");
  ASSERT_TRUE(client.wait_for_service(std::chrono::milliseconds(5000)));
  snake_msgs::srv::ResetSimulation_Request request;
  request.seed(11);
  request.random_start(true);
  auto reply = client.call(request, std::chrono::milliseconds(10000));
  ASSERT_TRUE(reply);
  EXPECT_TRUE(reply->success()) << reply->message();
  EXPECT_EQ(reply->message().rfind("start (", 0), 0u) << reply->message();
  EXPECT_LT(component.sim_time(), 0.2);  // sim time restarted
  EXPECT_EQ(component.state(), State::kActive);
  ASSERT_TRUE(snake_dc::test::wait_until([&] { return component.sim_time() > 0.1; }));  // and runs on
}

TEST(WorldFiles, RandomPegsKeepTheirClearanceFromTheStartBody) {
  auto w = world("peg_array");
  w.start.clearance = 0.05;
  const auto pegs = sim::place_obstacles(w);
  ASSERT_GT(pegs.size(), 200u);
  for (const auto& p : pegs) {
    // The start body lies on y = 0 from x = -1.056 to 0 (heading 0).
    const double cx = std::clamp(p.x, -1.056, 0.0);
    EXPECT_GE(std::hypot(p.x - cx, p.y) - p.radius - 0.0255, 0.05 - 1e-9) << p.x << " " << p.y;
  }
  sim::SnakeSimulator s(w, params());  // and the simulator accepts the start
  EXPECT_EQ(s.obstacles().size(), pegs.size());
}
