// Launch files are validated before anything starts; each error names the file, line and key.
#include <gtest/gtest.h>

#include <fstream>

#include "snake_dc/launch/component_executables.hpp"
#include "snake_dc/launch/launch_spec.hpp"

using snake_dc::launch::LaunchSpecError;
using snake_dc::launch::load_launch_spec;

namespace {

std::string write(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

std::string params_file() { return write("launch_params.yaml", "sim:\n  ros__parameters:\n    mode: lockstep\n"); }

/// The error of loading a launch file with `text`, without the launch file's path.
std::string error_of(const std::string& text) {
  // One file per test: ctest runs the tests of this file in parallel processes.
  const std::string path =
      write(std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_launch.yaml", text);
  try {
    load_launch_spec(path);
  } catch (const LaunchSpecError& e) {
    const std::string what = e.what();
    return what.rfind(path, 0) == 0 ? what.substr(path.size()) : what;
  }
  return "";
}

}  // namespace

TEST(LaunchSpec, ReadsNodesInOrderWithResolvedParameterFiles) {
  const std::string p = params_file();
  const auto spec = load_launch_spec(
      write("good.yaml",
            "launch:\n  name: t\n  namespace: /x\n  duration: 5\n  single_process: true\n  plots: false\n  nodes:\n"
            "    - {name: sim, executable: snake_sim, params: [" +
                p +
                "]}\n"
                "    - {name: hal, executable: snake_hal, respawn: true, respawn_delay: 0.5, nice: 10}\n"));
  EXPECT_EQ(spec.name, "t");
  EXPECT_EQ(spec.ns, "/x");
  EXPECT_EQ(spec.duration, 5.0);
  EXPECT_TRUE(spec.single_process);
  EXPECT_FALSE(spec.plots);
  ASSERT_EQ(spec.nodes.size(), 2u);
  EXPECT_EQ(spec.nodes[0].name, "sim");
  EXPECT_EQ(spec.nodes[0].line, 8);
  EXPECT_EQ(spec.nodes[0].params, std::vector<std::string>{p});
  EXPECT_EQ(spec.nodes[1].executable, "snake_hal");
  EXPECT_TRUE(spec.nodes[1].params.empty());
  EXPECT_FALSE(spec.nodes[0].respawn);
  EXPECT_TRUE(spec.nodes[1].respawn);
  EXPECT_EQ(spec.nodes[1].respawn_delay, 0.5);
  EXPECT_EQ(spec.nodes[0].nice, 0);
  EXPECT_EQ(spec.nodes[1].nice, 10);
}

TEST(LaunchSpec, NodeNamesMustBeUnique) {
  EXPECT_EQ(error_of("launch:\n  nodes:\n    - {name: sim, executable: snake_sim}\n"
                     "    - {name: sim, executable: snake_hal}\n"),
            ":4: key 'launch.nodes[1].name': node name 'sim' used twice (first at line 3)");
}

TEST(LaunchSpec, ExecutablesMustExist) {
  const std::string text = error_of("launch:\n  nodes:\n    - {name: sim, executable: snake_simm}\n");
  EXPECT_EQ(text.rfind(":3: key 'launch.nodes[0].executable': no executable 'snake_simm' next to this program (", 0),
            0u)
      << text;
  EXPECT_FALSE(snake_dc::launch::find_component_executable("snake_sim").empty());
  EXPECT_TRUE(snake_dc::launch::find_component_executable("../tools/snakectl").empty());  // names only
}

TEST(LaunchSpec, ParameterFilesMustExistAndParse) {
  EXPECT_EQ(error_of("launch:\n  nodes:\n    - name: sim\n      executable: snake_sim\n      params: [nowhere.yaml]\n"),
            ":5: key 'launch.nodes[0].params': parameter file 'nowhere.yaml' not found");
  const std::string bad = write("bad_params.yaml", "sim:\n  ros__parameters:\n    mode: a\n    mode: b\n");
  EXPECT_EQ(error_of("launch:\n  nodes:\n    - {name: sim, executable: snake_sim, params: [" + bad + "]}\n"),
            ":3: key 'launch.nodes[0].params': parameter file '" + bad + "' does not parse: " + bad +
                ":4: duplicate key 'sim.ros__parameters.mode' (first at line 3)");
}

TEST(LaunchSpec, UnknownKeysAndBadValuesAreRefused) {
  EXPECT_EQ(error_of("launch:\n  nodes:\n    - {name: sim, executable: snake_sim, parms: []}\n"),
            ":3: unknown key 'launch.nodes[0].parms' (expected one of executable, name, nice, params, respawn, "
            "respawn_delay)");
  EXPECT_EQ(error_of("launch:\n  nodes:\n    - {name: sim, executable: snake_sim, nice: -5}\n"),
            ":3: key 'launch.nodes[0].nice': expected a whole number in [0, 19], got '-5'");
  EXPECT_EQ(error_of("launch:\n  durration: 3\n  nodes:\n    - {name: sim, executable: snake_sim}\n"),
            ":2: unknown key 'launch.durration' (expected one of duration, name, namespace, nodes, output_dir, "
            "plots, single_process, traverse)");
  EXPECT_EQ(error_of("launch:\n  duration: long\n  nodes:\n    - {name: sim, executable: snake_sim}\n"),
            ":2: key 'launch.duration': expected a number in [0, 10000000], got 'long'");
  EXPECT_EQ(error_of("launch:\n  nodes:\n    - {name: my/sim, executable: snake_sim}\n"),
            ":3: key 'launch.nodes[0].name': expected a ROS node name ([A-Za-z0-9_], no '/'), got 'my/sim'");
  EXPECT_EQ(error_of("launch:\n  nodes: []\n"), ":2: key 'launch.nodes': expected a list of at least one node");
  EXPECT_EQ(error_of("nodes: []\n"), ": expected a top-level 'launch:' map");
  EXPECT_EQ(error_of("launch:\n  nodes:\n    - {name: sim, executable: snake_sim}\n  nodes:\n    - {name: a, "
                     "executable: snake_sim}\n"),
            ":4: duplicate key 'launch.nodes' (first at line 2)");
}

TEST(LaunchSpec, ATraverseGoalIsReadAndNeedsAController) {
  const auto spec = load_launch_spec(std::string(SNAKE_DC_TEST_SOURCE_DIR) + "/config/launch/traverse_demo.yaml");
  ASSERT_TRUE(spec.traverse);
  EXPECT_EQ(spec.traverse->x, 0.6);
  EXPECT_EQ(spec.traverse->y, 0.3);
  EXPECT_TRUE(spec.traverse->relative);
  EXPECT_EQ(spec.traverse->tolerance, 0.15);
  EXPECT_EQ(spec.traverse->timeout, 0.0);
  EXPECT_EQ(error_of("launch:\n  nodes:\n    - {name: sim, executable: snake_sim}\n  traverse: {x: 1}\n"),
            ":4: key 'launch.traverse': expected a node running snake_controller (it serves the Traverse action)");
  EXPECT_EQ(error_of("launch:\n  nodes:\n    - {name: c, executable: snake_controller}\n  traverse: {x: 1, z: 2}\n"),
            ":4: unknown key 'launch.traverse.z' (expected one of relative, timeout, tolerance, x, y)");
  EXPECT_EQ(error_of("launch:\n  nodes:\n    - {name: c, executable: snake_controller}\n  traverse: {tolerance: 0}\n"),
            ":4: key 'launch.traverse.tolerance': expected a number in [0.001, 100], got '0'");
}

TEST(LaunchSpec, NodeOverridesSplitAtTheNodesColon) {
  using snake_dc::launch::split_node_override;
  const auto ok = split_node_override("controller:lateral.stiffness:=2.0");
  ASSERT_TRUE(ok);
  EXPECT_EQ(ok->first, "controller");
  EXPECT_EQ(ok->second, "lateral.stiffness:=2.0");
  EXPECT_FALSE(split_node_override("lateral.stiffness:=2.0"));  // no node: the first colon is ":="'s
  EXPECT_FALSE(split_node_override("controller:strategy"));     // no ":="
  EXPECT_FALSE(split_node_override("controller"));
}

TEST(LaunchSpec, EveryShippedLaunchFileIsValid) {
  for (const char* file :
       {"launch/peg_array_demo.yaml", "launch/experiment_peg_array.yaml", "launch/experiment_rock_pile.yaml",
        "launch/loop_latency.yaml", "launch/hebi_imitation.yaml", "launch/sea_snake.yaml"}) {
    const std::string path = std::string(SNAKE_DC_TEST_SOURCE_DIR) + "/config/" + file;
    EXPECT_NO_THROW(load_launch_spec(path)) << path;
  }
}
