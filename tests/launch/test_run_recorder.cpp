// The run recorder against hand-made messages: columns follow the message sizes, mode switches
// and DC episodes counted in the frame that keeps the modes, nothing after the run's end; the
// obstacle field against the simulator's own markers of it.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <sstream>

#include <filesystem>
#include <fstream>

#include "../helpers/test_support.hpp"
#include "snake_dc/launch/run_recorder.hpp"
#include "snake_dc/sim/scene_messages.hpp"
#include "snake_dc/sim/world_config.hpp"

using snake_dc::launch::RunRecorder;
using snake_dc::launch::RunSummary;
using snake_dc::test::fresh_dir;
namespace fs = std::filesystem;

namespace {

std::string first_line(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  return line;
}

builtin_interfaces::msg::Time stamp(double t) {
  builtin_interfaces::msg::Time s;
  s.sec(static_cast<std::int32_t>(t));
  s.nanosec(static_cast<std::uint32_t>(std::llround((t - std::floor(t)) * 1e9)));
  return s;
}

snake_msgs::msg::ControllerState state(double t, const std::string& frame, std::vector<std::uint8_t> region_modes,
                                       std::uint8_t window_mode) {
  snake_msgs::msg::ControllerState m;
  m.header().stamp(stamp(t));
  m.lateral().absition_frame(frame);
  for (auto mode : region_modes) {
    snake_msgs::msg::RegionState r;
    r.mode(mode);
    m.lateral().regions().push_back(r);
  }
  snake_msgs::msg::WindowState w;
  w.id(1);
  w.s_left(0.2);
  w.s_right(0.6);
  w.mode(window_mode);
  m.lateral().windows().push_back(w);
  return m;
}

snake_msgs::msg::BodyState body(double t, double x, int links) {
  snake_msgs::msg::BodyState m;
  m.header().stamp(stamp(t));
  m.geometric_center().x(x);
  m.link_poses().resize(static_cast<std::size_t>(links));
  return m;
}

}  // namespace

TEST(RunRecorder, ColumnsFollowTheModuleCount) {
  const fs::path dir = fresh_dir("columns");
  RunRecorder rec(dir.string(), 0.0);
  sensor_msgs::msg::JointState js;
  js.position({0.1, 0.2, 0.3, 0.4});
  js.effort({1, 2, 3, 4});
  rec.on_joint_states(js);
  rec.on_ground_truth(body(0.0, 0.0, 5));
  RunSummary s;
  rec.finish(s);
  EXPECT_EQ(first_line(dir / "joint_states.csv"), "t,q0,q1,q2,q3,effort0,effort1,effort2,effort3");
  EXPECT_EQ(first_line(dir / "ground_truth.csv"),
            "t,cx,cy,cz,vx,vy,contacts,x0,y0,x1,y1,x2,y2,x3,y3,x4,y4,z0,z1,z2,z3,z4,roll0,roll1,roll2,roll3,roll4");
  EXPECT_EQ(first_line(dir / "joint_commands.csv"), "t");  // no command arrived
}

TEST(RunRecorder, EachLinksRollIsItsLateralAxisRiseOutOfTheGroundPlane) {
  // Link 0 rolled by 0.3 rad about its own x axis (quaternion (sin 0.15, 0, 0, cos 0.15)), link 1
  // yawed by 1 rad (no roll), link 2 rolled by -0.3 rad after a yaw of 0.5 rad.
  const fs::path dir = fresh_dir("roll");
  RunRecorder rec(dir.string(), 0.0);
  auto m = body(0.0, 0.0, 3);
  const auto set = [&](std::size_t i, const Eigen::Quaterniond& q) {
    m.link_poses()[i].orientation().x(q.x());
    m.link_poses()[i].orientation().y(q.y());
    m.link_poses()[i].orientation().z(q.z());
    m.link_poses()[i].orientation().w(q.w());
  };
  set(0, Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX())));
  set(1, Eigen::Quaterniond(Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitZ())));
  set(2, Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(-0.3, Eigen::Vector3d::UnitX())));
  rec.on_ground_truth(m);
  RunSummary s;
  rec.finish(s);
  const std::vector<double> v = snake_dc::test::first_csv_row((dir / "ground_truth.csv").string());
  ASSERT_EQ(v.size(), 7u + 3 * 3 + 3);
  EXPECT_NEAR(v[16], 0.3, 1e-9);
  EXPECT_NEAR(v[17], 0.0, 1e-9);
  EXPECT_NEAR(v[18], -0.3, 1e-9);
}

TEST(RunRecorder, RegionFrameCountsRegionSwitchesAndEpisodesNotWindowOnes) {
  const fs::path dir = fresh_dir("regions");
  RunRecorder rec(dir.string(), 10.0);
  rec.on_controller_state(state(0.0, "region", {0, 0, 0}, 0));
  rec.on_controller_state(state(1.0, "region", {0, 0, 1}, 1));   // posterior NC -> PDC: an episode
  rec.on_controller_state(state(2.0, "region", {0, 0, 0}, 0));   // back: a switch, no episode
  rec.on_controller_state(state(3.0, "region", {2, 0, 0}, 2));   // anterior NC -> NDC: an episode
  rec.on_controller_state(state(11.0, "region", {0, 0, 0}, 0));  // after the end: ignored
  RunSummary s;
  rec.finish(s);
  EXPECT_EQ(s.mode_switches, 3);
  EXPECT_EQ(s.dc_episodes, 2);
  // Each sample's mode gets the time since the previous sample (t = 0 counts nothing).
  EXPECT_DOUBLE_EQ(s.window_seconds_in_mode["lateral.NC"], 1.0);
  EXPECT_DOUBLE_EQ(s.window_seconds_in_mode["lateral.PDC"], 1.0);
  EXPECT_DOUBLE_EQ(s.window_seconds_in_mode["lateral.NDC"], 1.0);
}

TEST(RunRecorder, WindowFrameCountsWindowSwitches) {
  const fs::path dir = fresh_dir("windows");
  RunRecorder rec(dir.string(), 0.0);
  rec.on_controller_state(state(0.0, "window", {0, 0, 0}, 0));
  rec.on_controller_state(state(1.0, "window", {1, 1, 1}, 1));
  rec.on_controller_state(state(2.0, "window", {1, 1, 1}, 0));
  RunSummary s;
  rec.finish(s);
  EXPECT_EQ(s.mode_switches, 2);
  EXPECT_EQ(s.dc_episodes, 1);
}

TEST(RunRecorder, PathDisplacementAndTheEndOfTheRun) {
  const fs::path dir = fresh_dir("path");
  RunRecorder rec(dir.string(), 2.0);
  rec.on_ground_truth(body(0.0, 1.0, 17));
  rec.on_ground_truth(body(1.0, 2.0, 17));
  rec.on_ground_truth(body(2.0, 1.5, 17));
  rec.on_ground_truth(body(2.5, 9.0, 17));  // after the end: not part of the run
  EXPECT_DOUBLE_EQ(rec.progress().displacement_m, 0.5);
  RunSummary s;
  rec.finish(s);
  EXPECT_DOUBLE_EQ(s.path_length_m, 1.5);
  EXPECT_DOUBLE_EQ(s.displacement_xy_m[0], 0.5);
  EXPECT_DOUBLE_EQ(s.sim_time_s, 2.0);  // capped at the duration
  EXPECT_EQ(s.ground_truth_samples, 3u);
  EXPECT_EQ(s.rejected.size(), 1u);  // no HAL diagnostics arrived
}

// obstacles.csv comes from the simulator's /snake/obstacles; checked against the field the world
// file and seed make (place_obstacles), which is what the simulator builds its markers from.
TEST(RunRecorder, ObstaclesAreTheLatestFieldReceivedOneRowPerMarker) {
  const fs::path dir = fresh_dir("obstacles");
  RunRecorder recorder(dir.string(), 0.0);
  EXPECT_EQ(first_line(dir / "obstacles.csv"), "x,y,radius,sx,sy,yaw,z,sz");  // before any field
  EXPECT_TRUE(snake_dc::test::csv_rows(dir / "obstacles.csv").empty());
  for (const char* name : {"peg_array.yaml", "rock_pile.yaml"}) {  // the second replaces the first
    const auto world = snake_dc::sim::load_world_config(snake_dc::test::source(std::string("config/worlds/") + name));
    const auto field = snake_dc::sim::place_obstacles(world);
    ASSERT_FALSE(field.empty()) << name;
    recorder.on_obstacles(snake_dc::sim::obstacle_markers(field, world));
    const auto rows = snake_dc::test::csv_rows(dir / "obstacles.csv");
    ASSERT_EQ(rows.size(), field.size()) << name;
    const bool pegs = world.terrain == snake_dc::sim::Terrain::kPegArray;
    for (std::size_t i = 0; i < field.size(); ++i) {
      const auto& o = field[i];
      // x, y, radius, sx, sy, yaw, z, sz (6 significant digits); pegs: radius and centre, rocks: their box.
      const std::vector<double> expected = pegs ? std::vector<double>{o.x, o.y, o.radius, 0, 0, 0, o.z, 0}
                                                : std::vector<double>{o.x, o.y, 0, o.sx, o.sy, o.yaw, o.z, o.sz};
      ASSERT_EQ(rows[i].size(), expected.size());
      for (std::size_t c = 0; c < expected.size(); ++c)
        EXPECT_NEAR(rows[i][c], expected[c], 1e-5 * std::max(1.0, std::abs(expected[c])))
            << name << " row " << i << " column " << c;
    }
  }
}
