#include "snake_dc/experiment/experiment_config.hpp"

#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <fstream>

#include "snake_dc/runtime/config_files.hpp"
#include "snake_dc/runtime/ros_names.hpp"
#include "snake_dc/yaml/yaml_reader.hpp"

namespace snake_dc::experiment {

using Reader = yaml::YamlReader<ExperimentConfigError>;

namespace {

/// experiment.launch and its overrides: the launch file, which must run the simulator, HAL and controller.
void read_launch(const YAML::Node& x, const Reader& r, ExperimentConfig& c) {
  if (!x["launch"]) throw ExperimentConfigError(r.at(x) + ": key 'experiment.launch' is required (a launch file)");
  const std::string launch = r.string(x["launch"], "experiment.launch");
  c.launch_file = runtime::find_config_file(launch);
  if (c.launch_file.empty()) r.fail(x["launch"], "experiment.launch", "no such launch file '" + launch + "'");
  c.launch = launch::load_launch_spec(c.launch_file);
  if (const auto o = x["overrides"]) {
    if (!o.IsMap()) r.fail(o, "experiment.overrides", "expected a map of node name -> list of 'key:=value'");
    for (const auto& e : o) {
      const std::string node = e.first.Scalar();
      if (!c.launch.node_named(node))
        r.fail(e.first, "experiment.overrides." + node, "no node '" + node + "' in " + c.launch_file);
      for (const auto& v : r.strings(e.second, "experiment.overrides." + node)) {
        if (v.find(":=") == std::string::npos)
          r.fail(e.second, "experiment.overrides." + node, "expected 'key:=value', got '" + v + "'");
        c.overrides[node].push_back(v);
      }
    }
  }
  for (const char* exe : {"snake_sim", "snake_hal", "snake_controller"})
    if (!c.launch.node_running(exe))
      throw ExperimentConfigError(r.path + ": launch file " + c.launch_file + " has no node running " + exe);
}

/// experiment.strategies (at least one).
void read_strategies(const YAML::Node& x, const Reader& r, ExperimentConfig& c) {
  if (!x["strategies"]) throw ExperimentConfigError(r.at(x) + ": key 'experiment.strategies' is required");
  for (const auto& s : x["strategies"]) {
    const auto strategy = controller::strategy_from_string(r.string(s, "experiment.strategies"));
    if (!strategy)
      r.fail(s, "experiment.strategies",
             "expected " + std::string(controller::strategy_names()) + ", got '" + s.Scalar() + "'");
    c.strategies.push_back(*strategy);
  }
  if (c.strategies.empty()) r.fail(x["strategies"], "experiment.strategies", "expected at least one strategy");
}

/// experiment.perturbation, .jam and .calibration.
void read_perturbation(const YAML::Node& x, const Reader& r, ExperimentConfig& c) {
  if (const auto p = x["perturbation"]) {
    r.only(p, "experiment.perturbation", {"pose_jitter", "angle_noise", "torque_noise"});
    if (p["pose_jitter"])
      c.perturbation.pose_jitter = r.number(p["pose_jitter"], "experiment.perturbation.pose_jitter", 0, 1);
    if (p["angle_noise"])
      c.perturbation.angle_noise = r.number(p["angle_noise"], "experiment.perturbation.angle_noise", 0, 1);
    if (p["torque_noise"])
      c.perturbation.torque_noise = r.number(p["torque_noise"], "experiment.perturbation.torque_noise", 0, 100);
  }
  if (const auto j = x["jam"]) {
    r.only(j, "experiment.jam", {"window", "distance"});
    if (j["window"]) c.jam.window = r.number(j["window"], "experiment.jam.window", 0.1, 1e4);
    if (j["distance"]) c.jam.distance = r.number(j["distance"], "experiment.jam.distance", 0, 100);
  }
  if (const auto k = x["calibration"]) {
    r.only(k, "experiment.calibration", {"world", "cycles", "drift"});
    c.calibration.enabled = true;
    if (k["world"]) {
      c.calibration.world = r.string(k["world"], "experiment.calibration.world");
      if (runtime::find_config_file(c.calibration.world).empty())
        r.fail(k["world"], "experiment.calibration.world", "no such world file '" + c.calibration.world + "'");
    }
    if (k["cycles"]) c.calibration.cycles = r.number(k["cycles"], "experiment.calibration.cycles", 0.5, 100);
    if (k["drift"]) c.calibration.drift = r.number(k["drift"], "experiment.calibration.drift", 0, 1e4);
  }
}

/// experiment.schedule: strategy switches in increasing time.
void read_schedule(const YAML::Node& x, const Reader& r, ExperimentConfig& c) {
  if (const auto list = x["schedule"]) {
    if (!list.IsSequence()) r.fail(list, "experiment.schedule", "expected a list of {time: s, strategy: name}");
    for (const auto& e : list) {
      r.only(e, "experiment.schedule", {"time", "strategy"});
      if (!e["time"] || !e["strategy"]) r.fail(e, "experiment.schedule", "expected both time and strategy");
      StrategySwitch w;
      w.time = r.number(e["time"], "experiment.schedule.time", 0, 1e5);
      const auto strategy = controller::strategy_from_string(r.string(e["strategy"], "experiment.schedule.strategy"));
      if (!strategy)
        r.fail(e["strategy"], "experiment.schedule.strategy",
               "expected " + std::string(controller::strategy_names()) + ", got '" + e["strategy"].Scalar() + "'");
      w.strategy = *strategy;
      if (!c.schedule.empty() && w.time <= c.schedule.back().time)
        r.fail(e["time"], "experiment.schedule.time", "expected times in increasing order");
      c.schedule.push_back(w);
    }
  }
}

/// experiment.goal: the Traverse goal of each trial.
void read_goal(const YAML::Node& x, const Reader& r, ExperimentConfig& c) {
  if (const auto g = x["goal"]) {
    r.only(g, "experiment.goal", {"distance", "bearing", "tolerance", "start", "pose_source"});
    c.goal.enabled = true;
    auto range = [&](const char* key, double lo, double hi, double& min, double& max) {
      const std::string name = std::string("experiment.goal.") + key;
      const YAML::Node n = g[key];
      if (!n) return;
      if (!n.IsSequence() || n.size() != 2) r.fail(n, name, "expected [min, max]");
      min = r.number(n[0], name, lo, hi);
      max = r.number(n[1], name, lo, hi);
      if (min > max) r.fail(n, name, "expected min <= max");
    };
    range("distance", 0.0, 100.0, c.goal.distance_min, c.goal.distance_max);
    range("bearing", -180.0, 180.0, c.goal.bearing_min, c.goal.bearing_max);
    if (g["tolerance"]) c.goal.tolerance = r.number(g["tolerance"], "experiment.goal.tolerance", 1e-3, 10);
    if (g["start"]) c.goal.start = r.number(g["start"], "experiment.goal.start", 0, 1e5);
    if (g["pose_source"]) {
      c.goal.pose_source = r.string(g["pose_source"], "experiment.goal.pose_source");
      if (c.goal.pose_source != "odometry" && c.goal.pose_source != "truth")
        r.fail(g["pose_source"], "experiment.goal.pose_source",
               "expected odometry or truth, got '" + c.goal.pose_source + "'");
    }
    if (c.goal.start >= c.duration) r.fail(g, "experiment.goal.start", "expected a start before the duration");
  }
}

/// experiment.position_fixes: a position sensor's fixes given to the odometry.
void read_position_fixes(const YAML::Node& x, const Reader& r, ExperimentConfig& c) {
  if (const auto f = x["position_fixes"]) {
    r.only(f, "experiment.position_fixes", {"period", "sigma"});
    if (!f["period"]) r.fail(f, "experiment.position_fixes.period", "expected the seconds between fixes");
    c.position_fixes.period = r.number(f["period"], "experiment.position_fixes.period", 1e-3, 1e5);
    if (f["sigma"]) c.position_fixes.sigma = r.number(f["sigma"], "experiment.position_fixes.sigma", 0.0, 100.0);
  }
}

}  // namespace

ExperimentConfig load_experiment_config(const std::string& path) {
  const YAML::Node root = Reader::load(path, "experiment file");
  const Reader r{path};
  const YAML::Node x = root["experiment"];
  if (!x || !x.IsMap()) throw ExperimentConfigError(path + ": expected a top-level 'experiment:' map");
  r.only(x, "experiment",
         {"name", "launch", "overrides", "duration", "strategies", "poses", "pose_seed", "trials", "trial_seed",
          "perturbation", "jam", "sample_period", "calibration", "schedule", "goal", "position_fixes"});
  ExperimentConfig c;
  c.file = path;
  if (!x["name"]) throw ExperimentConfigError(r.at(x) + ": key 'experiment.name' is required");
  c.name = r.string(x["name"], "experiment.name");
  read_launch(x, r, c);
  if (x["duration"]) c.duration = r.number(x["duration"], "experiment.duration", 0.01, 1e5);
  read_strategies(x, r, c);
  if (x["poses"]) c.poses = static_cast<int>(r.integer(x["poses"], "experiment.poses", 1, 1000));
  if (x["pose_seed"])
    c.pose_seed = static_cast<std::uint64_t>(r.integer(x["pose_seed"], "experiment.pose_seed", 1, 4000000000LL));
  if (x["trials"]) c.trials = static_cast<int>(r.integer(x["trials"], "experiment.trials", 1, 1000));
  if (x["trial_seed"])
    c.trial_seed = static_cast<std::uint64_t>(r.integer(x["trial_seed"], "experiment.trial_seed", 1, 4000000000LL));
  read_perturbation(x, r, c);
  read_schedule(x, r, c);
  if (x["sample_period"]) c.sample_period = r.number(x["sample_period"], "experiment.sample_period", 0.001, 10);
  read_goal(x, r, c);
  read_position_fixes(x, r, c);
  return c;
}

std::vector<TrialSpec> trial_plan(const ExperimentConfig& config) {
  std::vector<TrialSpec> plan;
  for (const auto strategy : config.strategies)
    for (int pose = 0; pose < config.poses; ++pose)
      for (int trial = 0; trial < config.trials; ++trial) {
        TrialSpec t;
        t.index = static_cast<int>(plan.size());
        t.strategy = strategy;
        t.pose = pose;
        t.trial = trial;
        t.start_seed = config.pose_seed + static_cast<std::uint64_t>(pose);
        // Distinct per (pose, trial), shared by the strategies (common random numbers).
        t.noise_seed = config.trial_seed * std::uint64_t{1000003} +
                       static_cast<std::uint64_t>(pose) * std::uint64_t{1009} + static_cast<std::uint64_t>(trial) +
                       std::uint64_t{1};
        plan.push_back(t);
      }
  return plan;
}

std::map<std::string, std::vector<std::string>> trial_overrides(const ExperimentConfig& config,
                                                                const TrialSpec& trial) {
  auto out = config.overrides;
  if (auto it = config.strategy_overrides.find(trial.strategy); it != config.strategy_overrides.end())
    for (const auto& [node, list] : it->second) out[node].insert(out[node].end(), list.begin(), list.end());
  const auto number = override_number;
  auto& sim = out[config.launch.node_running("snake_sim")->name];
  sim.push_back("random_start:=true");
  sim.push_back("start_seed:=" + std::to_string(trial.start_seed));
  sim.push_back("noise_seed:=" + std::to_string(trial.noise_seed));
  sim.push_back("pose_jitter:=" + number(config.perturbation.pose_jitter));
  sim.push_back("angle_noise:=" + number(config.perturbation.angle_noise));
  sim.push_back("torque_noise:=" + number(config.perturbation.torque_noise));
  sim.push_back("ground_truth_period:=" + number(config.sample_period));
  sim.push_back("mode:=lockstep");
  out[config.launch.node_running("snake_controller")->name].push_back(
      "strategy:=" + std::string(controller::to_string(trial.strategy)));
  return out;
}

NodeParameters trial_node_parameters(const ExperimentConfig& config, const TrialSpec& trial,
                                     const std::string& executable) {
  const launch::NodeSpec* node = config.launch.node_running(executable);
  if (!node) throw ExperimentConfigError(config.launch_file + ": no node runs " + executable);
  NodeParameters out{runtime::node_fqn(config.launch.ns, node->name), node->params, node->overrides};
  const auto extra = trial_overrides(config, trial);
  if (auto it = extra.find(node->name); it != extra.end())
    out.overrides.insert(out.overrides.end(), it->second.begin(), it->second.end());
  return out;
}

std::string override_number(double value) {
  char text[64];
  std::snprintf(text, sizeof(text), "%.17g", value);
  std::string out(text);
  if (out.find_first_of(".eEn") == std::string::npos) out += ".0";  // a double, not an integer
  return out;
}

std::string trial_label(const TrialSpec& trial) {
  return std::string(controller::to_string(trial.strategy)) + "_p" + std::to_string(trial.pose) + "_t" +
         std::to_string(trial.trial);
}

}  // namespace snake_dc::experiment
