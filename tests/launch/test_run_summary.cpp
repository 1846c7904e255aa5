// summary.json of a run, read back by nlohmann-json as any consumer would.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>

#include "snake_dc/launch/run_summary.hpp"

using snake_dc::launch::RunSummary;

TEST(RunSummary, KeysInOrderNumbersToSixDigitsAndStringsEscaped) {
  RunSummary s;
  s.name = "demo \"quoted\"\n";
  s.strategy = "ds";
  s.sim_time_s = 120.0;
  s.wall_time_s = 13.916666666;
  s.displacement_xy_m = {3.0, 4.0};
  s.path_length_m = 5.123456789;
  s.absition_frame = "region";
  s.mode_switches = 3;
  s.dc_episodes = 1;
  s.window_seconds_in_mode = {{"lateral.NC", 12.3456789}, {"lateral.PDC", 0.5}};
  s.lateral_thresholds = {-1.2566370614, 1.2566370614};
  s.dorsal_thresholds = {-0.5, NAN};
  s.rejected = {{"controller_joint_states", 2}, {"hal_non_finite", 0}};
  s.ground_truth_samples = 1200;
  s.nodes = {{"sim", 0, 0, 0}, {"hal", 2, 0, 1}};
  s.files = {{"run.mcap", {{"/clock", {"rosgraph_msgs/msg/Clock", 24000}}}}, {"joint_states.csv", {}}};
  const auto j = nlohmann::ordered_json::parse(snake_dc::launch::run_summary_json(s));
  std::vector<std::string> keys;
  for (const auto& [k, v] : j.items()) keys.push_back(k);
  EXPECT_EQ(keys, (std::vector<std::string>{"name", "strategy", "sim_time_s", "wall_time_s", "real_time_factor",
                                            "displacement_m", "displacement_xy_m", "mean_velocity_m_s", "path_length_m",
                                            "absition_frame", "mode_switches", "dc_episodes", "window_seconds_in_mode",
                                            "thresholds", "rejected", "ground_truth_samples", "interrupted", "nodes",
                                            "files"}));
  EXPECT_EQ(j["nodes"]["hal"]["faults"], 2);
  EXPECT_EQ(j["nodes"]["hal"]["reactivations"], 1);
  EXPECT_EQ(j["nodes"]["sim"]["respawns"], 0);
  EXPECT_EQ(j["name"], "demo \"quoted\"\n");
  EXPECT_EQ(j["displacement_m"].get<double>(), 5.0);
  EXPECT_EQ(j["mean_velocity_m_s"].get<double>(), 0.0416667);
  EXPECT_EQ(j["real_time_factor"].get<double>(), 8.62275);  // 120 / 13.9166..., 6 significant digits
  EXPECT_EQ(j["path_length_m"].get<double>(), 5.12346);
  EXPECT_EQ(j["window_seconds_in_mode"]["lateral.NC"].get<double>(), 12.3457);
  EXPECT_EQ(j["thresholds"]["lateral"][0].get<double>(), -1.25664);
  EXPECT_TRUE(j["thresholds"]["dorsal"][1].is_null());  // NaN is not JSON
  EXPECT_EQ(j["rejected"]["controller_joint_states"].get<int>(), 2);
  EXPECT_EQ(j["ground_truth_samples"].get<int>(), 1200);
  EXPECT_FALSE(j["interrupted"].get<bool>());
  EXPECT_EQ(j["files"]["run.mcap"]["/clock"]["type"], "rosgraph_msgs/msg/Clock");
  EXPECT_EQ(j["files"]["run.mcap"]["/clock"]["messages"], 24000);
  EXPECT_TRUE(j["files"]["joint_states.csv"].empty());
}
