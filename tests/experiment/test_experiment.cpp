// The experiment library: the experiment file, the trial plan, the metrics against closed forms,
// the in-process path against the DDS path, and the trial records.
#include <gtest/gtest.h>
#include <signal.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "../helpers/test_support.hpp"
#include "snake_dc/experiment/closed_loop_trial.hpp"
#include "snake_dc/experiment/experiment_report.hpp"
#include "snake_dc/experiment/trial_record.hpp"
#include "snake_dc/runtime/child_process.hpp"

using namespace snake_dc;
using namespace snake_dc::experiment;
using namespace snake_dc::test;
namespace fs = std::filesystem;

namespace {

std::string write_file(const std::string& name, const std::string& text) {
  const fs::path path = fs::temp_directory_path() / (fresh("experiment") + "_" + name);
  std::ofstream(path) << text;
  return path.string();
}

std::string load_error(const std::string& text) {
  try {
    load_experiment_config(write_file("bad.yaml", text));
  } catch (const ExperimentConfigError& e) {
    return e.what();
  }
  return "no error";
}

ExperimentConfig peg_array(double duration) {
  ExperimentConfig c = load_experiment_config(source("config/experiments/peg_array.yaml"));
  c.duration = duration;
  return c;
}

const char* kGood = "experiment:\n  name: t\n  launch: launch/experiment_peg_array.yaml\n  strategies: [nc, ds]\n";

}  // namespace

TEST(ExperimentConfig, ReadsTheShippedFiles) {
  const auto c = load_experiment_config(source("config/experiments/peg_array.yaml"));
  EXPECT_EQ(c.name, "peg_array");
  EXPECT_EQ(c.strategies.size(), 5u);  // the paper's four and ds_pdc
  EXPECT_EQ(c.strategies.back(), controller::Strategy::kDynamicalSystemPdc);
  EXPECT_EQ(c.poses, 5);
  EXPECT_EQ(c.trials, 4);
  EXPECT_DOUBLE_EQ(c.duration, 120.0);
  EXPECT_EQ(trial_plan(c).size(), 100u);
  EXPECT_TRUE(c.calibration.enabled);
  EXPECT_EQ(c.calibration.world, "worlds/flat_board_3d.yaml");
  for (const char* name : {"rock_pile", "peg_array_skin", "peg_array_dense", "peg_array_planar"}) {
    const auto r = load_experiment_config(source(std::string("config/experiments/") + name + ".yaml"));
    EXPECT_EQ(trial_plan(r).size(), 100u) << name;
    EXPECT_TRUE(r.calibration.enabled) << name;
  }
}

TEST(ExperimentConfig, TheFig3ProtocolSwitchesStrategiesAtTheCaptionsTimes) {
  const auto c = load_experiment_config(source("config/experiments/fig3_amplitude.yaml"));
  ASSERT_EQ(c.schedule.size(), 4u);
  const std::pair<double, controller::Strategy> expected[] = {{5.0, controller::Strategy::kPositive},
                                                              {14.0, controller::Strategy::kNominal},
                                                              {19.0, controller::Strategy::kNegative},
                                                              {32.0, controller::Strategy::kNominal}};
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(c.schedule[i].time, expected[i].first);
    EXPECT_EQ(c.schedule[i].strategy, expected[i].second);
  }
  EXPECT_EQ(c.strategies, std::vector<controller::Strategy>{controller::Strategy::kNominal});
  EXPECT_NE(std::find(c.overrides.at("controller").begin(), c.overrides.at("controller").end(), "centralised:=true"),
            c.overrides.at("controller").end());
}

TEST(ExperimentConfig, ReadsAGoalTaskAndNamesWhatIsWrongWithOne) {
  const auto c = load_experiment_config(source("config/experiments/goal_rock_pile.yaml"));
  ASSERT_TRUE(c.goal.enabled);
  EXPECT_EQ(c.goal.distance_min, 0.4);
  EXPECT_EQ(c.goal.distance_max, 0.8);
  EXPECT_EQ(c.goal.bearing_min, -60.0);
  EXPECT_EQ(c.goal.tolerance, 0.15);
  EXPECT_FALSE(load_experiment_config(source("config/experiments/rock_pile.yaml")).goal.enabled);
  EXPECT_NE(load_error(std::string(kGood) + "  goal: {distance: [1.0, 0.5]}\n")
                .find(":5: key 'experiment.goal.distance': expected min <= max"),
            std::string::npos);
  EXPECT_NE(load_error(std::string(kGood) + "  goal: {bearing: 30}\n")
                .find(":5: key 'experiment.goal.bearing': expected [min, max]"),
            std::string::npos);
  EXPECT_NE(load_error(std::string(kGood) + "  goal: {heading: 3}\n").find("unknown key 'experiment.goal.heading'"),
            std::string::npos);
  EXPECT_NE(load_error(std::string(kGood) + "  duration: 10\n  goal: {start: 20}\n")
                .find("key 'experiment.goal.start': expected a start before the duration"),
            std::string::npos);
}

// The goal trial as the controller runs a Traverse goal, on open ground with the outdoor skin
// (where the odometry holds): it turns to a goal 50 deg to the left, goes on toward the target
// inside the tolerance and ends within it by the true chassis; every strategy gets the same goal
// (drawn from the noise seed).
TEST(GoalTask, AGoalOnOpenGroundIsReachedByTheTrueChassis) {
  auto c = load_experiment_config(source("config/experiments/goal_rock_pile.yaml"));
  c.overrides["sim"].push_back("world_file:=worlds/flat_3d.yaml");
  c.calibration.enabled = false;
  c.duration = 40.0;
  c.poses = 1;
  c.trials = 1;
  c.goal.distance_min = c.goal.distance_max = 0.5;
  c.goal.bearing_min = c.goal.bearing_max = 50.0;
  const auto plan = trial_plan(c);
  const TrialResult r = run_trial_in_process(c, plan.front());
  ASSERT_TRUE(r.error.empty()) << r.error;
  ASSERT_TRUE(r.goal.sent);
  EXPECT_EQ(r.goal.outcome, "reached");
  EXPECT_LT(r.goal.odometry_remaining, 0.1)
      << "it goes on past the tolerance's edge (0.15 m) to its closest approach or traverse.arrival_radius";
  EXPECT_LT(r.goal.true_remaining, 0.15) << "the true chassis is inside the tolerance too";
  EXPECT_GT(r.body.heading_change, 0.4) << "it turned left, toward the goal";
  EXPECT_LT(r.sim_seconds, c.duration) << "the trial ends with its goal";
  EXPECT_EQ(r.goal.distance, 0.5);
  EXPECT_EQ(r.goal.bearing, 50.0);
  auto random = c;
  random.goal.distance_min = 0.4;
  random.goal.distance_max = 0.8;
  random.duration = 3.0;
  const auto spec = trial_plan(random);
  const TrialResult a = run_trial_in_process(random, spec[0]);
  const TrialResult b = run_trial_in_process(random, spec[1]);  // the other strategy, same pose and trial
  EXPECT_NE(a.spec.strategy, b.spec.strategy);
  EXPECT_EQ(a.goal.distance, b.goal.distance);
  EXPECT_GT(a.goal.distance, 0.4);
  EXPECT_LT(a.goal.distance, 0.8);
}

// The odometry among pegs in the simulator, the friction law's gain measured where it is largest
// (docs/performance.md "Odometry"): a PDC trial on the skin peg board (tuning pose seed 901), 60 s;
// per_axis, the ground's own law, errs by less than half of what coulomb does on the same trial.
TEST(OdometryTrial, PerAxisHalvesTheFrictionBalancesErrorOnAPdcPegBoardTrial) {
  auto c = load_experiment_config(source("config/experiments/peg_array_skin.yaml"));
  c.strategies = {controller::Strategy::kPositive};
  c.poses = 1;
  c.trials = 1;
  c.pose_seed = 901;
  c.duration = 60.0;
  c.calibration.enabled = false;
  auto with = [&](const std::string& law) {
    auto v = c;
    v.overrides["controller"].push_back("odometry.friction_law:=" + law);
    const TrialResult r = run_trial_in_process(v, trial_plan(v).front());
    EXPECT_TRUE(r.error.empty()) << r.error;
    return r.odometry;
  };
  const auto coulomb = with("coulomb"), per_axis = with("per_axis");
  ASSERT_GT(coulomb.travel, 1.0) << "PDC crawls through the pegs";
  EXPECT_EQ(per_axis.travel, coulomb.travel) << "the estimator does not change the trial";
  EXPECT_LT(per_axis.position_error, 0.5 * coulomb.position_error)
      << "per_axis " << per_axis.position_error << " m, coulomb " << coulomb.position_error << " m of "
      << coulomb.travel << " m";
}

// A position sensor the robot does not have (experiment.position_fixes): fixes of the true chassis
// given to the odometry's filter hold its error near their noise on the bare peg board, where the
// joints alone lose the body (docs/performance.md "Odometry": the body goes tail first there).
TEST(OdometryTrial, PositionFixesHoldTheErrorNearTheirNoiseWhereTheJointsAloneLoseTheBody) {
  auto c = peg_array(20.0);
  c.strategies = {controller::Strategy::kNominal};
  c.poses = 1;
  c.trials = 1;
  c.pose_seed = 901;
  c.calibration.enabled = false;
  const TrialResult alone = run_trial_in_process(c, trial_plan(c).front());
  ASSERT_TRUE(alone.error.empty()) << alone.error;
  c.position_fixes = {1.0, 0.02};
  const TrialResult fixed = run_trial_in_process(c, trial_plan(c).front());
  ASSERT_TRUE(fixed.error.empty()) << fixed.error;
  EXPECT_EQ(fixed.odometry.travel, alone.odometry.travel) << "the fixes change the estimate, not the trial";
  ASSERT_GT(alone.odometry.position_error, 0.3) << "the joints alone lose the body here";
  // The fixes' 0.02 m and the bare board's drift between them (0.04 m/s alone): 0.095 m at the end
  // of this trial against 0.83 m alone.
  EXPECT_LT(fixed.odometry.position_error, 0.25 * alone.odometry.position_error);
  // The filter knows the fixes hold it (0.035 m against 0.41 m); its process noise is the joints'
  // own, too small for the bare board's drift between fixes, so the truth is inside 2 sigma in a
  // tenth of the samples (docs/goal_reaching.md "With position fixes"), not asserted here.
  EXPECT_LT(fixed.odometry.sigma, 0.25 * alone.odometry.sigma);
}

TEST(ExperimentConfig, ReadsPositionFixesAndNamesWhatIsWrongWithThem) {
  const auto c = load_experiment_config(
      write_file("fixes.yaml", std::string(kGood) + "  position_fixes: {period: 5, sigma: 0.1}\n"));
  EXPECT_EQ(c.position_fixes.period, 5.0);
  EXPECT_EQ(c.position_fixes.sigma, 0.1);
  EXPECT_EQ(load_experiment_config(write_file("none.yaml", kGood)).position_fixes.period, 0.0);
  EXPECT_NE(load_error(std::string(kGood) + "  position_fixes: {sigma: 0.1}\n")
                .find(":5: key 'experiment.position_fixes.period': expected the seconds between fixes"),
            std::string::npos);
  EXPECT_NE(load_error(std::string(kGood) + "  position_fixes: {period: 0}\n")
                .find(":5: key 'experiment.position_fixes.period': expected a number in [0.001, 100000], got '0'"),
            std::string::npos);
  EXPECT_NE(load_error(std::string(kGood) + "  position_fixes: {period: 1, heading: 0.1}\n")
                .find("unknown key 'experiment.position_fixes.heading'"),
            std::string::npos);
}

TEST(ExperimentConfig, EachErrorNamesFileLineAndKey) {
  EXPECT_NE(load_error(std::string(kGood) + "  schedule: [{time: 5, strategy: fast}]\n")
                .find(":5: key 'experiment.schedule.strategy': expected nc, pdc, ndc, ds or ds_pdc, got 'fast'"),
            std::string::npos);
  EXPECT_NE(load_error(std::string(kGood) + "  schedule: [{time: 5, strategy: pdc}, {time: 4, strategy: nc}]\n")
                .find(":5: key 'experiment.schedule.time': expected times in increasing order"),
            std::string::npos);
  EXPECT_NE(load_error(std::string(kGood) + "  schedule: [{time: 5}]\n")
                .find(":5: key 'experiment.schedule': expected both time and strategy"),
            std::string::npos);
  EXPECT_NE(load_error(std::string(kGood) + "  trials: many\n")
                .find("_bad.yaml:5: key 'experiment.trials': expected a whole number in [1, 1000], got 'many'"),
            std::string::npos);
  EXPECT_NE(
      load_error(std::string(kGood) + "  colour: red\n").find(":5: unknown key 'experiment.colour' (expected one of"),
      std::string::npos);
  EXPECT_NE(load_error("experiment:\n  name: t\n  launch: launch/experiment_peg_array.yaml\n  strategies: [nc, fast]\n")
                .find(":4: key 'experiment.strategies': expected nc, pdc, ndc, ds or ds_pdc, got 'fast'"),
            std::string::npos);
  EXPECT_NE(load_error("experiment:\n  name: t\n  launch: launch/nope.yaml\n  strategies: [nc]\n")
                .find(":3: key 'experiment.launch': no such launch file 'launch/nope.yaml'"),
            std::string::npos);
  EXPECT_NE(load_error(std::string(kGood) + "  overrides: {planner: ['a:=1']}\n")
                .find("key 'experiment.overrides.planner': no node 'planner' in"),
            std::string::npos);
  EXPECT_NE(load_error(std::string(kGood) + "  perturbation: {torque_noise: -1}\n")
                .find("key 'experiment.perturbation.torque_noise': expected a number in [0, 100], got '-1'"),
            std::string::npos);
  EXPECT_NE(load_error("experiment:\n  name: t\n  strategies: [nc]\n").find("key 'experiment.launch' is required"),
            std::string::npos);
  EXPECT_NE(load_error("experiment: [").find("YAML syntax error"), std::string::npos);
  EXPECT_NE(load_error(std::string(kGood) + "  calibration: {world: worlds/nope.yaml}\n")
                .find(":5: key 'experiment.calibration.world': no such world file 'worlds/nope.yaml'"),
            std::string::npos);
  EXPECT_NE(load_error(std::string(kGood) + "  calibration: {cycles: 0}\n")
                .find("key 'experiment.calibration.cycles': expected a number in [0.5, 100], got '0'"),
            std::string::npos);
  EXPECT_NE(load_error(std::string(kGood) + "  calibration: {ground: flat}\n")
                .find("unknown key 'experiment.calibration.ground'"),
            std::string::npos);
}

TEST(OpenGroundCalibration, WritesTheOffsetsTheTrialsLoadAndMeasuresTheDrift) {
  ExperimentConfig config = load_experiment_config(write_file(
      "cal.yaml", std::string(kGood) + "  calibration: {world: worlds/flat.yaml, cycles: 2.0, drift: 10.0}\n"));
  ASSERT_TRUE(config.calibration.enabled);
  config.overrides["controller"].push_back("absition_frame:=region");
  const std::string file = (fs::temp_directory_path() / (fresh("offsets") + ".yaml")).string();
  const CalibrationRun cal = run_open_ground_calibration(config, file);
  ASSERT_TRUE(cal.run.error.empty()) << cal.run.error;
  // Two cycles at omega 1.5 rad/s, then the drift run: the whole run's length.
  EXPECT_NEAR(cal.run.sim_seconds, 2.0 * 2.0 * M_PI / 1.5 + 10.0, 0.01);
  ASSERT_EQ(cal.region_drift[0].size(), 3u);  // region_count 3
  for (double peak : cal.region_drift[0]) EXPECT_GT(peak, 0.0);
  // The file holds the offsets the run measured; a trial that loads it starts from them.
  use_calibration_file(config, trial_plan(config)[0].strategy, file);
  config.duration = 2.0;
  const TrialResult trial = run_trial_in_process(config, trial_plan(config)[0]);
  ASSERT_TRUE(trial.error.empty()) << trial.error;
  EXPECT_EQ(trial.lateral_offset, cal.run.lateral_offset);
  EXPECT_LT(cal.run.lateral_offset, 0.0);  // ground friction lowers the amplitude
  std::ifstream in(file);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("lateral_regions: ["), std::string::npos) << text;
}

TEST(TrialPlan, StrategiesMeetTheSamePosesAndPerturbations) {
  auto c = peg_array(1.0);
  const auto plan = trial_plan(c);
  std::set<std::uint64_t> noise_seeds;
  for (const auto& t : plan) {
    EXPECT_EQ(t.start_seed, c.pose_seed + static_cast<std::uint64_t>(t.pose));
    if (t.strategy == plan.front().strategy) noise_seeds.insert(t.noise_seed);
    for (const auto& u : plan) {  // the same (pose, trial) has the same seeds under every strategy
      if (u.pose == t.pose && u.trial == t.trial) {
        EXPECT_EQ(u.noise_seed, t.noise_seed);
      }
    }
  }
  EXPECT_EQ(noise_seeds.size(), static_cast<std::size_t>(c.poses * c.trials));  // all distinct
  const auto overrides = trial_overrides(c, plan[7]);
  const auto& sim = overrides.at("sim");
  EXPECT_NE(std::find(sim.begin(), sim.end(), "start_seed:=" + std::to_string(plan[7].start_seed)), sim.end());
  EXPECT_NE(std::find(sim.begin(), sim.end(), "torque_noise:=0.050000000000000003"), sim.end());
  EXPECT_EQ(overrides.at("controller").back(), "strategy:=nc");
}

TEST(TrialMetrics, DisplacementVelocityAndJamsMatchClosedForms) {
  // 0.05 m/s along x for 10 s, stopped for 8 s, then 0.05 m/s along y for 2 s; samples every 0.02 s.
  std::vector<TrajectorySample> path;
  for (int k = 0; k <= 1000; ++k) {
    const double t = 0.02 * k;
    TrajectorySample s{t, 0.05 * std::min(t, 10.0), 0.05 * std::max(0.0, t - 18.0), 0.0};
    path.push_back(s);
  }
  const TrialMetrics m = trial_metrics(path, JamCriterion{5.0, 0.02}, 20.0);
  EXPECT_NEAR(m.displacement, std::hypot(0.5, 0.1), 1e-12);
  EXPECT_NEAR(m.mean_velocity, std::hypot(0.5, 0.1) / 20.0, 1e-12);
  EXPECT_NEAR(m.path_length, 0.6, 1e-9);
  EXPECT_EQ(m.jams, 1);
  // Jammed once the last 5 s moved < 2 cm: 0.05 (15 - t) < 0.02 from t = 14.6 s, until 2 cm of y
  // at 18.4 s: 3.8 s.
  EXPECT_NEAR(m.jammed_time, 3.8, 0.05);
}

TEST(ClosedLoopTrial, AScheduleSwitchesTheStrategyAtItsTimesAndRunsInProcessOnly) {
  // An NC trial told to go PDC at 1 s: its window time splits 1 : 2 between NC and PDC (to the
  // control period), and A_d is sampled with the trajectory.
  auto c = peg_array(3.0);
  c.calibration.enabled = false;
  c.schedule = {{1.0, controller::Strategy::kPositive}};
  const TrialSpec trial = trial_plan(c)[0];
  ASSERT_EQ(trial.strategy, controller::Strategy::kNominal);
  const TrialResult r = run_trial_in_process(c, trial);
  ASSERT_TRUE(r.error.empty()) << r.error;
  const double total = r.mode_time[0] + r.mode_time[1] + r.mode_time[2];
  EXPECT_NEAR(r.mode_time[1] / total, 2.0 / 3.0, 0.01);
  EXPECT_EQ(r.mode_time[2], 0.0);
  ASSERT_EQ(r.amplitude_trace.size(), r.trajectory.size());
  EXPECT_GT(r.amplitude_trace[25], 0.4);  // at 0.5 s: near A0 = pi/5, below it (the ground squeezes)
  EXPECT_LT(r.amplitude_trace[25], M_PI / 5);
  const TrialResult dds = run_trial_through_dds(c, trial, built("snake_launch"), "/nonexistent", "/x");
  EXPECT_EQ(dds.error, "a strategy schedule runs in-process only (not through snake_launch)");
}

TEST(ClosedLoopTrial, InProcessAndThroughDdsGiveTheSameTrajectory) {
  auto c = peg_array(3.0);
  const TrialSpec trial = trial_plan(c)[static_cast<std::size_t>(3 * c.poses * c.trials + 5)];  // ds, with noise
  ASSERT_EQ(trial.strategy, controller::Strategy::kDynamicalSystem);
  const TrialResult local = run_trial_in_process(c, trial);
  ASSERT_TRUE(local.error.empty()) << local.error;
  const std::string out = (fs::temp_directory_path() / fresh("experiment_dds")).string();
  const TrialResult dds = run_trial_through_dds(c, trial, built("snake_launch"), out, "/" + fresh("exp"));
  ASSERT_TRUE(dds.error.empty()) << dds.error;
  ASSERT_EQ(local.trajectory.size(), 151u);
  ASSERT_EQ(dds.trajectory.size(), local.trajectory.size());
  for (std::size_t i = 0; i < local.trajectory.size(); ++i) {
    const auto& a = local.trajectory[i];
    const auto& b = dds.trajectory[i];
    ASSERT_NEAR(a.t, b.t, 1e-9);
    ASSERT_EQ(a.x, b.x) << "t = " << a.t;  // bit for bit: the same computations in the same order
    ASSERT_EQ(a.y, b.y) << "t = " << a.t;
  }
  EXPECT_GT(local.metrics.displacement, 0.05);  // it moved: the comparison is not of two still snakes
  EXPECT_EQ(local.metrics.displacement, dds.metrics.displacement);
}

TEST(TrialRecord, RoundTripsEveryBit) {
  auto c = peg_array(0.5);
  TrialResult r = run_trial_in_process(c, trial_plan(c)[3]);
  ASSERT_TRUE(r.error.empty()) << r.error;
  r.error = "two\nlines";
  r.goal.sent = true;
  r.goal.outcome = "jammed";
  r.goal.true_closest = 0.1 / 3.0;
  const std::string text = encode_trial_record(r);
  std::istringstream in(text);
  std::string first;
  std::getline(in, first);
  TrialResult back;
  ASSERT_TRUE(decode_trial_record(first, in, back));
  EXPECT_EQ(back.spec.index, 3);
  EXPECT_EQ(back.error, "two lines");
  EXPECT_EQ(back.start_heading, r.start_heading);
  EXPECT_EQ(back.mean_amplitude[0], r.mean_amplitude[0]);
  EXPECT_EQ(back.wall_seconds, r.wall_seconds);
  EXPECT_EQ(back.self_contact_time, r.self_contact_time);
  EXPECT_TRUE(back.goal.sent);
  EXPECT_EQ(back.goal.outcome, "jammed");
  EXPECT_EQ(back.goal.true_closest, r.goal.true_closest);
  ASSERT_EQ(back.trajectory.size(), r.trajectory.size());
  for (std::size_t i = 0; i < r.trajectory.size(); ++i) ASSERT_EQ(back.trajectory[i].x, r.trajectory[i].x);
  std::istringstream cut(text.substr(0, text.size() / 2));
  std::getline(cut, first);
  EXPECT_FALSE(decode_trial_record(first, cut, back));
}
