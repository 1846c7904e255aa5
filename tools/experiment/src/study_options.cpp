#include "snake_dc/experiment/study_options.hpp"

#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "snake_dc/experiment/study_folder.hpp"
#include "snake_dc/launch/launch_spec.hpp"
#include "snake_dc/runtime/config_files.hpp"

namespace snake_dc::experiment {

namespace fs = std::filesystem;

void add_study_options(CLI::App& app, StudyOptions& o) {
  app.add_option("experiment_file", o.file,
                 "Experiment file (a path, or one under config/: experiments/peg_array.yaml)")
      ->required();
  app.add_option("--duration", o.duration, "Seconds of sim time per trial (default: the file's)")
      ->check(CLI::PositiveNumber);
  app.add_option("--poses", o.poses, "Initial poses (default: the file's)")->check(CLI::PositiveNumber);
  app.add_option("--trials", o.trials, "Trials per pose (default: the file's)")->check(CLI::PositiveNumber);
  app.add_option("--strategies", o.strategies,
                 "Comma-separated strategies: " + std::string(controller::strategy_names()));
  app.add_option("--pose-seed", o.pose_seed, "Seed of the initial poses (default: the file's)")
      ->check(CLI::PositiveNumber);
  app.add_option("--trial-seed", o.trial_seed, "Seed of the perturbations (default: the file's)")
      ->check(CLI::PositiveNumber);
  app.add_flag("--dds", o.dds, "Run each trial through snake_launch (the components over Fast DDS)");
  app.add_option("--calibrate-on", o.calibrate_on, "Open-ground world for the friction calibration before the trials");
  app.add_flag("--no-calibration", o.no_calibration, "Skip the experiment file's calibration");
  app.add_option("--calibration-drift", o.calibration_drift,
                 "Seconds of sim time the open-ground drift is measured after the calibration (default: the file's)")
      ->check(CLI::Range(0.0, 1e4));
  app.add_option("--position-fixes", o.position_fixes,
                 "A position fix of the true chassis every PERIOD s with SIGMA m of noise, given to the odometry "
                 "(a sensor the robot does not have; default: the file's)")
      ->expected(2)
      ->type_name("PERIOD SIGMA")
      ->check(CLI::NonNegativeNumber);
  app.add_option("-p,--param", o.overrides, "Parameter override NODE:key:=value for a node of the launch (repeatable)")
      ->allow_extra_args(false);
}

std::vector<std::string> study_arguments(const StudyOptions& o) {
  auto number = [](double x) {
    char text[40];
    std::snprintf(text, sizeof(text), "%.17g", x);
    return std::string(text);
  };
  std::vector<std::string> a = {fs::absolute(runtime::find_config_file(o.file)).lexically_normal().string()};
  if (o.duration > 0) a.insert(a.end(), {"--duration", number(o.duration)});
  if (o.poses > 0) a.insert(a.end(), {"--poses", std::to_string(o.poses)});
  if (o.trials > 0) a.insert(a.end(), {"--trials", std::to_string(o.trials)});
  if (!o.strategies.empty()) a.insert(a.end(), {"--strategies", o.strategies});
  if (o.pose_seed > 0) a.insert(a.end(), {"--pose-seed", std::to_string(o.pose_seed)});
  if (o.trial_seed > 0) a.insert(a.end(), {"--trial-seed", std::to_string(o.trial_seed)});
  if (o.dds) a.push_back("--dds");
  if (!o.calibrate_on.empty()) a.insert(a.end(), {"--calibrate-on", o.calibrate_on});
  if (o.no_calibration) a.push_back("--no-calibration");
  if (o.calibration_drift >= 0) a.insert(a.end(), {"--calibration-drift", number(o.calibration_drift)});
  if (!o.position_fixes.empty())
    a.insert(a.end(), {"--position-fixes", number(o.position_fixes[0]), number(o.position_fixes[1])});
  for (const auto& p : o.overrides) a.insert(a.end(), {"-p", p});
  return a;
}

ExperimentConfig resolve_study(const StudyOptions& o) {
  const std::string path = runtime::find_config_file(o.file);
  if (path.empty()) throw StudyError("no such experiment file '" + o.file + "'");
  ExperimentConfig config;
  try {
    config = load_experiment_config(path);
  } catch (const std::exception& e) {
    throw StudyError(e.what());
  }
  for (const auto& p : o.overrides) {
    const auto split = launch::split_node_override(p);
    if (!split) throw StudyError("-p: expected NODE:key:=value, got '" + p + "'");
    const auto& [node, setting] = *split;
    if (!config.launch.node_named(node)) throw StudyError("-p: no node '" + node + "' in " + config.launch_file);
    config.overrides[node].push_back(setting);
  }
  if (!o.calibrate_on.empty() && o.no_calibration)
    throw StudyError("--calibrate-on and --no-calibration exclude each other");
  if (!o.calibrate_on.empty()) {
    if (runtime::find_config_file(o.calibrate_on).empty())
      throw StudyError("--calibrate-on: no such world file '" + o.calibrate_on + "'");
    config.calibration.enabled = true;
    config.calibration.world = o.calibrate_on;
  }
  if (o.no_calibration) config.calibration.enabled = false;
  if (o.calibration_drift >= 0) config.calibration.drift = o.calibration_drift;
  if (o.pose_seed > 0) config.pose_seed = static_cast<std::uint64_t>(o.pose_seed);
  if (o.trial_seed > 0) config.trial_seed = static_cast<std::uint64_t>(o.trial_seed);
  if (o.duration > 0) config.duration = o.duration;
  if (o.poses > 0) config.poses = o.poses;
  if (o.trials > 0) config.trials = o.trials;
  if (!o.position_fixes.empty()) {
    if (o.position_fixes[0] <= 0) throw StudyError("--position-fixes: expected a period above 0 s");
    config.position_fixes = {o.position_fixes[0], o.position_fixes[1]};
  }
  if (o.dds && config.position_fixes.period > 0)
    throw StudyError("position fixes are given in-process only (not through snake_launch)");
  if (!o.strategies.empty()) {
    config.strategies.clear();
    std::stringstream list(o.strategies);
    for (std::string s; std::getline(list, s, ',');) {
      const auto strategy = controller::strategy_from_string(s);
      if (!strategy)
        throw StudyError("--strategies: expected " + std::string(controller::strategy_names()) + ", got '" + s + "'");
      config.strategies.push_back(*strategy);
    }
  }
  return config;
}

std::string study_file_text(const ExperimentConfig& config, const StudyOptions& o) {
  nlohmann::ordered_json j;
  j["study"] = nlohmann::ordered_json::parse(study_identity(config, o.dds));
  j["arguments"] = study_arguments(o);
  return j.dump(2);
}

}  // namespace snake_dc::experiment
