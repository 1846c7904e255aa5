#include "snake_dc/experiment/closed_loop_trial.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <random>
#include <sstream>

#include "body_motion_statistics.hpp"
#include "goal_run.hpp"
#include "odometry_check.hpp"
#include "snake_dc/controller/controller_loop.hpp"
#include "snake_dc/controller/controller_settings.hpp"
#include "snake_dc/controller/traverse_goal.hpp"
#include "snake_dc/hal/hal_setup.hpp"
#include "snake_dc/runtime/child_process.hpp"
#include "snake_dc/runtime/parameters.hpp"
#include "snake_dc/runtime/ros_names.hpp"
#include "snake_dc/runtime/time_conversions.hpp"
#include "snake_dc/sim/simulator_setup.hpp"
#include "window_statistics.hpp"

namespace snake_dc::experiment {
namespace {

namespace fs = std::filesystem;
using controller::Plane;

double wall_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

using NodeOverrides = std::map<std::string, std::vector<std::string>>;

/// The parameters node `executable` of the launch gets for this trial, `last` after the trial's.
runtime::Parameters trial_parameters(const ExperimentConfig& config, const TrialSpec& trial,
                                     const std::string& executable, const runtime::ParameterDeclarations& declarations,
                                     const NodeOverrides& last) {
  NodeParameters node = trial_node_parameters(config, trial, executable);
  if (auto it = last.find(config.launch.node_running(executable)->name); it != last.end())
    node.overrides.insert(node.overrides.end(), it->second.begin(), it->second.end());
  return runtime::Parameters::load(declarations, node.files, node.fqn, node.overrides);
}

/// Called once a trial ends, with its controller and statistics.
using TrialFinish = std::function<void(const controller::DirectionalComplianceController&, const WindowStatistics&)>;

/// The in-process loop; `last` overrides come after the trial's.
TrialResult run_closed_loop(const ExperimentConfig& config, const TrialSpec& trial,
                            const std::function<void(double)>& progress, const NodeOverrides& last,
                            const TrialFinish& finish) {
  const auto t0 = std::chrono::steady_clock::now();
  TrialResult result;
  result.spec = trial;
  try {
    const sim::SimulatorSetup ss = sim::simulator_setup_from(
        trial_parameters(config, trial, "snake_sim", sim::declare_simulator_parameters(), last));
    const hal::HalSetup hs =
        hal::hal_setup_from(trial_parameters(config, trial, "snake_hal", hal::declare_hal_parameters(), last));
    const controller::ControllerSetup cs = controller::controller_setup_from(
        trial_parameters(config, trial, "snake_controller", controller::declare_controller_parameters(), last));

    sim::SnakeSimulator simulator(ss.world, ss.params);
    result.start_x = simulator.start().x;
    result.start_y = simulator.start().y;
    result.start_heading = simulator.start().heading;
    hal::HalCore hal(hs.calibration, hs.settings.core);
    hal.reset(0.0);
    hal.set_active(true, 0.0);
    controller::ControllerLoop loop(cs);  // the controller component's step
    const controller::DirectionalComplianceController& core = loop.core();

    const auto n = static_cast<Eigen::Index>(cs.params.module_count);
    std::vector<double> setpoints(static_cast<std::size_t>(n));
    modules::FeedbackFrame feedback;
    hal::JointStates states;
    modules::CommandFrame command;
    std::optional<modules::CommandFrame> immediate;
    std::string error;
    WindowStatistics modes;
    BodyMotionStatistics motion;
    OdometryCheck odometry(ss.params.robot_urdf, cs.settings.odometry, config.position_fixes, trial.noise_seed);
    GoalRun goal(config.goal, cs, trial.noise_seed);
    double next_sample = 0.0, last_time = 0.0, last_report = 0.0;
    result.trajectory.reserve(static_cast<std::size_t>(config.duration / config.sample_period) + 2);
    auto sample = [&] {
      const Eigen::Vector3d c = simulator.body().geometric_center;
      result.trajectory.push_back({simulator.time(), c.x(), c.y(), c.z()});
      double amplitude = 0, weight = 0;
      for (const controller::Window& w : core.windows(Plane::kLateral)) {
        amplitude += w.presence * w.amplitude;
        weight += w.presence;
      }
      result.amplitude_trace.push_back(weight > 0 ? amplitude / weight : 0.0);
      next_sample += config.sample_period;
    };
    std::size_t next_switch = 0;
    while (true) {
      if (simulator.time() + 1e-12 >= next_sample) sample();  // as the simulator component's ground truth
      if (simulator.time() >= config.duration - 1e-9) break;
      simulator.sample_feedback(feedback);
      if (!hal.on_feedback(feedback, simulator.time(), states, error, immediate))
        throw std::runtime_error("HAL refused the feedback: " + error);
      // As the controller component: the stamp through a message, the step from the joint state.
      const std::optional<double> time =
          loop.take_joint_state(runtime::to_seconds(runtime::from_ns(states.stamp_ns)), states.position.data(),
                                states.position.size(), states.effort.data(), states.effort.size(), false);
      if (!time)
        throw std::runtime_error("the controller refused the joint state at t = " + std::to_string(simulator.time()));
      odometry.update(*time, states, simulator);
      const std::optional<controller::TeleopCommand> goal_command = goal.update(*time, odometry, result);
      if (goal.ended()) break;  // the trial ends with its goal
      while (next_switch < config.schedule.size() && *time + 1e-9 >= config.schedule[next_switch].time)
        loop.core().set_strategy(config.schedule[next_switch++].strategy);
      if (loop.update(*time, states.position.data(), states.effort.data(), goal_command) != controller::StepStatus::kOk)
        throw std::runtime_error("the controller refused the joint state at t = " + std::to_string(*time));
      if (loop.rejected_commands() > 0) throw std::runtime_error("the goal's command was refused by the teleop");
      for (Eigen::Index i = 0; i < n; ++i) setpoints[static_cast<std::size_t>(i)] = core.setpoints()[i];
      if (hal.on_command(states.stamp_ns, setpoints, {}, simulator.time(), command) == hal::CommandResult::kForwarded)
        simulator.apply_commands(command.modules);
      if (!core.calibrating()) {
        modes.update(core, Plane::kLateral, *time - last_time, result);
        modes.update(core, Plane::kDorsal, *time - last_time, result);
      }
      last_time = *time;
      for (int k = 0; k < ss.steps_per_period; ++k) simulator.step();
      motion.update(simulator, ss.settings.control_period, result);
      if (progress && simulator.time() - last_report >= 1.0) {
        progress(simulator.time());
        last_report = simulator.time();
      }
    }
    modes.finish(result);
    motion.finish(result);
    odometry.finish(result);
    goal.finish(result);
    if (finish) finish(core, modes);
    result.lateral_offset = core.friction_offset(Plane::kLateral);
    result.dorsal_offset = core.friction_offset(Plane::kDorsal);
    result.rejected_commands = simulator.rejected_commands();
    result.sim_seconds = simulator.time();
  } catch (const std::exception& e) {
    result.error = e.what();
  }
  result.metrics = trial_metrics(result.trajectory, config.jam, config.duration);
  result.wall_seconds = wall_since(t0);
  if (progress) progress(config.duration);
  return result;
}

}  // namespace

TrialResult run_trial_in_process(const ExperimentConfig& config, const TrialSpec& trial,
                                 const std::function<void(double)>& progress) {
  return run_closed_loop(config, trial, progress, {}, {});
}

CalibrationRun run_open_ground_calibration(const ExperimentConfig& config, const std::string& file,
                                           controller::Strategy strategy) {
  const std::string sim = config.launch.node_running("snake_sim")->name;
  const std::string controller = config.launch.node_running("snake_controller")->name;
  ExperimentConfig open = config;
  open.strategy_overrides.clear();
  const NodeOverrides last = {
      {sim, {"world_file:=" + config.calibration.world, "random_start:=false", "pose_jitter:=0.0"}},
      {controller,
       {"friction_calibration:=startup", "calibration_cycles:=" + override_number(config.calibration.cycles),
        "calibration_file:=\"\""}}};
  TrialSpec spec;
  spec.strategy = strategy;
  spec.start_seed = 1;
  spec.noise_seed = config.trial_seed * std::uint64_t{1000003};  // sensor noise as the trials have it
  // The controller's own startup calibration length (the cycles in gait time), then the drift.
  open.duration = controller::controller_setup_from(trial_parameters(open, spec, "snake_controller",
                                                                     controller::declare_controller_parameters(), last))
                      .calibration_duration +
                  config.calibration.drift;
  CalibrationRun out;
  out.file = file;
  out.run =
      run_closed_loop(open, spec, {}, last,
                      [&](const controller::DirectionalComplianceController& core, const WindowStatistics& stats) {
                        controller::write_friction_offsets(
                            file, core, "snake_experiment's open-ground calibration on " + config.calibration.world);
                        for (std::size_t p = 0; p < 2; ++p) out.region_drift[p] = stats.region_peak(p);
                      });
  if (!out.run.error.empty())
    throw std::runtime_error("open-ground calibration on " + config.calibration.world + ": " + out.run.error);
  return out;
}

void use_calibration_file(ExperimentConfig& config, controller::Strategy strategy, const std::string& file) {
  auto& o = config.strategy_overrides[strategy][config.launch.node_running("snake_controller")->name];
  o.push_back("friction_calibration:=file");
  o.push_back("calibration_file:=" + file);
}

TrialResult run_trial_through_dds(const ExperimentConfig& config, const TrialSpec& trial,
                                  const std::string& snake_launch, const std::string& output_dir, const std::string& ns,
                                  bool record) {
  const auto t0 = std::chrono::steady_clock::now();
  TrialResult result;
  result.spec = trial;
  if (!config.schedule.empty()) {
    result.error = "a strategy schedule runs in-process only (not through snake_launch)";
    return result;
  }
  if (config.position_fixes.period > 0) {
    result.error = "position fixes are given in-process only (not through snake_launch)";
    return result;
  }
  fs::create_directories(output_dir);
  std::vector<std::string> args = {snake_launch,
                                   config.launch_file,
                                   "--duration",
                                   std::to_string(config.duration),
                                   "--output",
                                   output_dir,
                                   "--no-plots",
                                   "--namespace",
                                   ns};
  if (!record) args.insert(args.end(), {"--no-bag", "--no-video"});
  for (const auto& [node, overrides] : trial_overrides(config, trial))
    for (const auto& o : overrides) args.insert(args.end(), {"-p", node + ":" + o});
  const std::string log = (fs::path(output_dir) / "snake_launch.log").string();
  const pid_t pid = runtime::spawn_process(args, log);
  const int code = pid > 0 ? runtime::wait_process(pid) : -1;
  result.wall_seconds = wall_since(t0);
  if (code != 0) {
    result.error = "snake_launch exited with " + std::to_string(code) + " (log: " + log + ")";
    return result;
  }
  fs::path run_dir;
  for (const auto& e : fs::directory_iterator(output_dir))
    if (e.is_directory() && fs::exists(e.path() / "ground_truth.csv")) run_dir = e.path();
  std::ifstream in(run_dir / "ground_truth.csv");
  std::string line;
  std::getline(in, line);  // header: t,cx,cy,cz,...
  while (std::getline(in, line)) {
    std::stringstream fields(line);
    TrajectorySample s;
    char comma = 0;
    if (!(fields >> s.t >> comma >> s.x >> comma >> s.y >> comma >> s.z)) continue;
    if (s.t > config.duration + 1e-9) break;  // the launch stops a little after the duration
    result.trajectory.push_back(s);
  }
  if (result.trajectory.empty())
    result.error = "no ground truth in " + (run_dir / "ground_truth.csv").string();
  else
    result.sim_seconds = result.trajectory.back().t;
  result.metrics = trial_metrics(result.trajectory, config.jam, config.duration);
  return result;
}

}  // namespace snake_dc::experiment
