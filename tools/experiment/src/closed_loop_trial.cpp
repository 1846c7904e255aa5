#include "snake_dc/experiment/closed_loop_trial.hpp"

#include "snake_dc/geometry/body_attitude.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <random>
#include <sstream>

#include "snake_dc/controller/body_odometry.hpp"
#include "snake_dc/controller/controller_component.hpp"
#include "snake_dc/controller/joint_state_step.hpp"
#include "snake_dc/controller/teleop.hpp"
#include "snake_dc/controller/traverse_goal.hpp"
#include "snake_dc/geometry/virtual_chassis.hpp"
#include "snake_dc/hal/hal_component.hpp"
#include "snake_dc/robot_model/urdf_chain.hpp"
#include "snake_dc/runtime/child_process.hpp"
#include "snake_dc/runtime/parameters.hpp"
#include "snake_dc/runtime/ros_names.hpp"
#include "snake_dc/runtime/time_conversions.hpp"
#include "snake_dc/sim/simulator_component.hpp"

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
  const launch::NodeSpec& node = *config.launch.node_running(executable);
  std::vector<std::string> overrides = node.overrides;
  for (const NodeOverrides& extra : {trial_overrides(config, trial), last})
    if (auto it = extra.find(node.name); it != extra.end())
      overrides.insert(overrides.end(), it->second.begin(), it->second.end());
  return runtime::Parameters::load(declarations, node.params, runtime::node_fqn(config.launch.ns, node.name),
                                   overrides);
}

/// Window mode changes, time per mode, peak absitions and mean amplitudes; windows followed by id.
/// In the region frame the switches are counted on the regions (a window crossing into a region
/// of another mode is no switch).
class WindowStatistics {
 public:
  void update(const controller::DirectionalComplianceController& core, Plane p, double dt, TrialResult& out) {
    const controller::ActivationWindows& windows = core.windows(p);
    const auto plane = static_cast<std::size_t>(p);
    const bool by_region = core.params().absition_frame == controller::AbsitionFrame::kRegion;
    if (by_region) {
      region_peak_[plane].resize(static_cast<std::size_t>(core.region_count()), 0.0);
      for (int r = 0; r < core.region_count(); ++r) {
        const controller::BodyRegion& region = core.region(p, r);
        auto& last = region_mode_[plane][static_cast<std::size_t>(r)];
        if (last && region.mode != *last) ++out.mode_switches;
        last = region.mode;
        region_peak_[plane][static_cast<std::size_t>(r)] =
            std::max(region_peak_[plane][static_cast<std::size_t>(r)], std::abs(region.absition));
      }
    }
    for (std::size_t j = 0; j < windows.size(); ++j) {
      const controller::Window& w = windows[j];
      auto& slot = last_[plane][w.id % kSlots];
      if (!by_region && slot.first == w.id && slot.second != w.mode) ++out.mode_switches;
      slot = {w.id, w.mode};
      out.mode_time[static_cast<int>(w.mode)] += dt * w.presence;
      out.absition_peak[plane] = std::max(out.absition_peak[plane], std::abs(w.absition));
      if (p == Plane::kLateral && w.presence > 0)
        out.body.amplitude_peak = std::max(out.body.amplitude_peak, w.amplitude);
      amplitude_sum_[plane] += dt * w.presence * w.amplitude;
      weight_[plane] += dt * w.presence;
    }
  }
  /// Writes the mean amplitudes into `out`.
  void finish(TrialResult& out) const {
    for (std::size_t p = 0; p < 2; ++p) out.mean_amplitude[p] = weight_[p] > 0 ? amplitude_sum_[p] / weight_[p] : 0.0;
  }
  /// Peak |absition| per region (region frame), per plane.
  const std::vector<double>& region_peak(std::size_t plane) const { return region_peak_[plane]; }

 private:
  std::array<std::array<std::optional<controller::ComplianceMode>, controller::kMaxBodyRegions>, 2> region_mode_{};
  std::array<std::vector<double>, 2> region_peak_{};
  static constexpr std::size_t kSlots = 64;  // more than ever alive at once
  // Slots start with an id no window has (id 0 is the first window born).
  static constexpr std::pair<std::uint32_t, controller::ComplianceMode> kEmpty{UINT32_MAX,
                                                                               controller::ComplianceMode::kNominal};
  std::array<std::array<std::pair<std::uint32_t, controller::ComplianceMode>, kSlots>, 2> last_ = [] {
    std::array<std::array<std::pair<std::uint32_t, controller::ComplianceMode>, kSlots>, 2> slots{};
    for (auto& plane : slots) plane.fill(kEmpty);
    return slots;
  }();
  std::array<double, 2> amplitude_sum_{}, weight_{};
};

/// Roll, lift and self-contact of the body, sampled once per control period.
class BodyMotionStatistics {
 public:
  void update(const sim::SnakeSimulator& simulator, double dt, TrialResult& out) {
    const bool touching = simulator.self_contact_count() > 0;
    if (touching) out.self_contact_time += dt;
    if (touching && !touching_) ++out.body.self_contact_episodes;
    touching_ = touching;
    if (simulator.planar()) return;
    const sim::BodyTruth truth = simulator.body();
    const std::vector<double> clearance = simulator.link_clearances();
    bool lifted = false;
    double twist_step = 0;
    const bool have_twist = twist_.size() == truth.link_orientations.size();
    twist_.resize(truth.link_orientations.size());
    for (std::size_t i = 0; i < truth.link_orientations.size(); ++i) {
      const double roll = geometry::link_roll(truth.link_orientations[i]);
      out.body.roll_peak = std::max(out.body.roll_peak, std::abs(roll));
      roll_sum_ += std::abs(roll) * dt;
      weight_ += dt;
      lifted |= clearance[i] > kLiftHeight;
      const double twist = geometry::link_twist(truth.link_orientations[i]);
      if (have_twist) twist_step += geometry::angle_step(twist_[i], twist);
      twist_[i] = twist;
    }
    out.body.roll_travel += twist_step / static_cast<double>(std::max<std::size_t>(1, twist_.size()));
    const double heading = geometry::body_heading(truth.link_positions);
    if (have_heading_) out.body.heading_change += geometry::angle_step(heading_, heading);
    heading_ = heading;
    have_heading_ = true;
    if (lifted) out.body.lift_time += dt;
  }
  void finish(TrialResult& out) const { out.body.roll_mean = weight_ > 0 ? roll_sum_ / weight_ : 0.0; }

 private:
  bool touching_ = false;
  double roll_sum_ = 0, weight_ = 0;
  std::vector<double> twist_;  // each link's last twist, rad
  double heading_ = 0;
  bool have_heading_ = false;
};

/// The controller's odometry beside the truth: the estimate from what the HAL reports, the truth
/// from the same virtual chassis of the true link poses, compared at the end.
class OdometryCheck {
 public:
  OdometryCheck(const std::string& urdf_file, const controller::OdometryParams& params)
      : chain_(read_chain(urdf_file)), odometry_(chain_, params) {}
  void update(double time, const hal::JointStates& states, const sim::SnakeSimulator& simulator) {
    std::vector<std::array<double, 4>> orientations(states.imu.size());
    for (std::size_t i = 0; i < states.imu.size(); ++i) orientations[i] = states.imu[i].orientation;
    if (!odometry_.update(time, states.position, orientations, states.effort)) return;
    const sim::BodyTruth truth = simulator.body();
    std::vector<Eigen::Vector3d> points = {truth.link_positions[0]};
    for (std::size_t i = 0; i < chain_.size(); ++i) {
      const Eigen::Vector4d& q = truth.link_orientations[i + 1];
      points.push_back(truth.link_positions[i + 1] +
                       Eigen::Quaterniond(q[3], q[0], q[1], q[2]) * chain_.module_centres[i]);
    }
    truth_ = geometry::virtual_chassis(points, have_truth_ ? &truth_ : nullptr);
    if (!have_truth_) start_ = truth_.origin;
    if (time + 1e-9 >= next_check_) {  // the covariance's coverage, once a second
      next_check_ += 1.0;
      ++checks_;
      covered_ += odometry_.filter().position_distance2((truth_.origin - start_).head<2>()) <= 4.0;
    }
    if (have_truth_) travel_ += (truth_.origin - last_).head<2>().norm();
    last_ = truth_.origin;
    have_truth_ = true;
  }
  /// The estimate (valid after the first update) and the true chassis (valid once have_truth()).
  const controller::BodyPose& pose() const { return odometry_.pose(); }
  bool have_truth() const { return have_truth_; }
  Eigen::Vector2d true_position() const { return truth_.origin.head<2>(); }
  double true_heading() const { return std::atan2(truth_.rotation(1, 0), truth_.rotation(0, 0)); }
  void finish(TrialResult& out) const {
    if (!have_truth_) return;
    const controller::BodyPose& p = odometry_.pose();
    out.odometry.position_error = (p.position.head<2>() - (truth_.origin - start_).head<2>()).norm();
    const double yaw = std::atan2(truth_.rotation(1, 0), truth_.rotation(0, 0));
    out.odometry.heading_error = std::remainder(p.heading - yaw, 2.0 * M_PI);
    out.odometry.travel = travel_;
    out.odometry.coverage = checks_ ? static_cast<double>(covered_) / static_cast<double>(checks_) : 0.0;
    const Eigen::Matrix2d p2 = odometry_.filter().covariance().topLeftCorner<2, 2>();
    out.odometry.sigma = std::sqrt(std::max(0.0, Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(p2).eigenvalues()[1]));
  }

 private:
  static geometry::ChainModel read_chain(const std::string& file) {
    std::ifstream in(file);
    std::stringstream text;
    text << in.rdbuf();
    return robot_model::read_urdf_chain(text.str(), file);
  }
  geometry::ChainModel chain_;
  controller::BodyOdometry odometry_;
  geometry::ChassisFrame truth_;
  Eigen::Vector3d start_ = Eigen::Vector3d::Zero(), last_ = Eigen::Vector3d::Zero();
  double travel_ = 0;
  bool have_truth_ = false;
  double next_check_ = 0.0;
  long checks_ = 0, covered_ = 0;
};

/// The trial's Traverse goal (GoalTask), run as the controller component runs one: the
/// TraverseGoal on the odometry's pose, its command through a Teleop onto the core's gait.
class GoalRun {
 public:
  GoalRun(const GoalTask& task, const controller::ControllerSetup& cs, std::uint64_t seed) : task_(task), cs_(cs) {
    std::mt19937_64 random(seed ^ 0x9e3779b97f4a7c15ull);  // its own stream: the noise draws are unchanged
    distance_ = std::uniform_real_distribution<double>(task.distance_min, task.distance_max)(random);
    bearing_ = std::uniform_real_distribution<double>(task.bearing_min, task.bearing_max)(random);
  }
  /// One control step at `time` (dt after the last); true once the goal has ended.
  bool update(double time, double dt, const OdometryCheck& odometry, controller::DirectionalComplianceController& core,
              TrialResult& out) {
    if (!task_.enabled || ended_ || time + 1e-9 < task_.start || !odometry.have_truth()) return ended_;
    const controller::BodyPose& p = odometry.pose();
    controller::PlanarPose pose{p.time, p.position.head<2>(), p.heading, p.distance};
    if (task_.pose_source == "truth") {  // motion capture: the true chassis in the odom frame's axes
      pose.position = odometry.true_position();
      pose.heading = odometry.true_heading();
    }
    if (!goal_) {
      controller::TraverseRequest request;
      const double b = bearing_ * M_PI / 180.0;
      request.target = {distance_ * std::cos(b), distance_ * std::sin(b)};
      request.relative = true;
      request.tolerance = task_.tolerance;
      goal_.emplace(request, cs_.settings.traverse, cs_.settings.teleop, pose);
      const double h = odometry.true_heading();
      true_target_ = odometry.true_position() + distance_ * Eigen::Vector2d(std::cos(h + b), std::sin(h + b));
      controller::NamedGait forward;
      forward.lateral = core.params().lateral.gait;
      forward.dorsal = core.params().dorsal.gait;
      teleop_.emplace(cs_.settings.teleop, forward, cs_.sidewind_gait, cs_.turn_gait);
      out.goal.sent = true;
      out.goal.distance = distance_;
      out.goal.bearing = bearing_;
      out.goal.true_closest = (odometry.true_position() - true_target_).norm();
      start_ = time;
      last_true_ = odometry.true_position();
      last_path_time_ = time;
    }
    const controller::TraverseGoal::Step step = goal_->update(pose);
    if (const std::string why = teleop_->command(time, step.command); !why.empty())
      throw std::runtime_error("the goal's command was refused by the teleop: " + why);
    const controller::Teleop::Output drive = teleop_->update(time, dt);
    // As the component's drive_teleop: a gait that changed is set (each set starts a blend).
    if (!(drive.lateral == core.params().lateral.gait)) core.set_gait(Plane::kLateral, drive.lateral);
    if (!core.params().planar && !(drive.dorsal == core.params().dorsal.gait))
      core.set_gait(Plane::kDorsal, drive.dorsal);
    const Eigen::Vector2d truth = odometry.true_position();
    if (time - last_path_time_ >= kPathPeriod) {  // the chassis sways with the gait: sample the path at 1 s
      out.goal.true_path += (truth - last_true_).norm();
      last_true_ = truth;
      last_path_time_ = time;
    }
    out.goal.true_remaining = (truth - true_target_).norm();
    out.goal.true_closest = std::min(out.goal.true_closest, out.goal.true_remaining);
    out.goal.odometry_remaining = step.distance_remaining;
    out.goal.time = time - start_;
    out.goal.outcome = controller::to_string(step.outcome);
    ended_ = step.outcome != controller::TraverseOutcome::kRunning;
    return ended_;
  }
  /// At the trial's end: a goal still running has timed out (the trial's duration).
  void finish(TrialResult& out) const {
    if (out.goal.sent && !ended_) out.goal.outcome = controller::to_string(controller::TraverseOutcome::kTimedOut);
  }

 private:
  GoalTask task_;
  const controller::ControllerSetup& cs_;
  static constexpr double kPathPeriod = 1.0;  // s
  double distance_ = 0, bearing_ = 0, start_ = 0, last_path_time_ = 0;
  std::optional<controller::TraverseGoal> goal_;
  std::optional<controller::Teleop> teleop_;
  Eigen::Vector2d true_target_ = Eigen::Vector2d::Zero(), last_true_ = Eigen::Vector2d::Zero();
  bool ended_ = false;
};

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
    const sim::SimulationSetup ss = sim::simulation_setup_from(
        trial_parameters(config, trial, "snake_sim", sim::SimulatorComponent::declare(), last));
    const hal::HalSetup hs =
        hal::hal_setup_from(trial_parameters(config, trial, "snake_hal", hal::HalComponent::declare(), last));
    const controller::ControllerSetup cs = controller::controller_setup_from(
        trial_parameters(config, trial, "snake_controller", controller::declare_controller_parameters(), last));

    sim::SnakeSimulator simulator(ss.world, ss.params);
    result.start_x = simulator.start().x;
    result.start_y = simulator.start().y;
    result.start_heading = simulator.start().heading;
    hal::HalCore hal(hs.calibration, hs.params);
    hal.reset(0.0);
    hal.set_active(true, 0.0);
    const auto core_owner = controller::make_controller_core(cs);
    controller::DirectionalComplianceController& core = *core_owner;
    controller::StartupCalibration calibration(cs.calibration_duration);

    const auto n = static_cast<Eigen::Index>(cs.params.module_count);
    Eigen::VectorXd angles(n), torques(n);
    std::vector<double> setpoints(static_cast<std::size_t>(n));
    modules::FeedbackFrame feedback;
    hal::JointStates states;
    modules::CommandFrame command;
    std::optional<modules::CommandFrame> immediate;
    std::string error;
    WindowStatistics modes;
    BodyMotionStatistics motion;
    OdometryCheck odometry(ss.params.robot_urdf, cs.settings.odometry);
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
      const double time = runtime::to_seconds(runtime::from_ns(states.stamp_ns));
      odometry.update(time, states, simulator);
      if (goal.update(time, time - last_time, odometry, core, result)) break;  // the trial ends with its goal
      while (next_switch < config.schedule.size() && time + 1e-9 >= config.schedule[next_switch].time)
        core.set_strategy(config.schedule[next_switch++].strategy);
      if (controller::step_from_joint_state(core, calibration, time, states.position.data(), states.effort.data(),
                                            angles, torques)
              .status != controller::StepStatus::kOk)
        throw std::runtime_error("the controller refused the joint state at t = " + std::to_string(time));
      for (Eigen::Index i = 0; i < n; ++i) setpoints[static_cast<std::size_t>(i)] = core.setpoints()[i];
      if (hal.on_command(states.stamp_ns, setpoints, {}, simulator.time(), command) == hal::CommandResult::kForwarded)
        simulator.apply_commands(command.modules);
      if (!core.calibrating()) {
        modes.update(core, Plane::kLateral, time - last_time, result);
        modes.update(core, Plane::kDorsal, time - last_time, result);
      }
      last_time = time;
      for (int k = 0; k < ss.steps_per_period; ++k) simulator.step();
      motion.update(simulator, ss.control_period, result);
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
