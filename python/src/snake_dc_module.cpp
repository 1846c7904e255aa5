// snake_dc's Python module (pybind11): the controller's per-step logic, the simulator behind the
// HAL, and the experiment harness's in-process trials and studies, as the C++ programs run them.
// Each piece is built through the same setup function and parameter table as its component, so
// names, defaults, checks and messages are the C++ ones (a bad parameter raises ValueError with
// the C++ message). Arrays come and go as numpy float64 arrays; the GIL is released while physics
// steps, a trial or a study runs.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "snake_dc/controller/controller_loop.hpp"
#include "snake_dc/controller/controller_settings.hpp"
#include "snake_dc/controller/controller_setup.hpp"
#include "snake_dc/controller/traverse_goal.hpp"
#include "snake_dc/experiment/closed_loop_trial.hpp"
#include "snake_dc/experiment/experiment_config.hpp"
#include "snake_dc/experiment/study_options.hpp"
#include "snake_dc/experiment/study_run.hpp"
#include "snake_dc/hal/hal_core.hpp"
#include "snake_dc/hal/hal_setup.hpp"
#include "snake_dc/runtime/config_files.hpp"
#include "snake_dc/runtime/parameters.hpp"
#include "snake_dc/runtime/time_conversions.hpp"
#include "snake_dc/sim/simulator_setup.hpp"
#include "snake_dc/sim/snake_simulator.hpp"

namespace py = pybind11;
using namespace snake_dc;

namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

/// "key:=value" overrides: `overrides` as given, then the dict's (Python values as the YAML parser
/// reads them).
std::vector<std::string> overrides_of(const py::dict& kwargs, std::vector<std::string> out = {}) {
  for (const auto& [key, value] : kwargs) {
    std::string text;
    if (py::isinstance<py::bool_>(value))
      text = value.cast<bool>() ? "true" : "false";
    else if (py::isinstance<py::float_>(value))
      text = experiment::override_number(value.cast<double>());
    else if (py::isinstance<py::int_>(value))
      text = std::to_string(value.cast<long long>());
    else if (py::isinstance<py::str>(value))
      text = "\"" + value.cast<std::string>() + "\"";
    else
      throw py::value_error("parameter '" + key.cast<std::string>() + "': expected a bool, number or string");
    out.push_back(key.cast<std::string>() + ":=" + text);
  }
  return out;
}

/// Runs `f` (a setup, a load, a study); every C++ error becomes a ValueError with its message as
/// it is.
template <class Build>
auto build(Build f) {
  try {
    return f();
  } catch (const py::error_already_set&) {
    throw;
  } catch (const std::exception& e) {
    throw py::value_error(e.what());
  }
}

std::vector<std::string> found(const std::vector<std::string>& files) {
  std::vector<std::string> out;
  for (const auto& f : files) {
    const std::string path = runtime::find_config_file(f);
    out.push_back(path.empty() ? f : path);
  }
  return out;
}

Array vector_array(const Eigen::VectorXd& v) {
  Array a(v.size());
  std::copy(v.data(), v.data() + v.size(), a.mutable_data());
  return a;
}

Array doubles(const std::vector<double>& v) {
  Array a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

const double* checked(const Array& a, std::size_t n, const char* name) {
  if (a.ndim() != 1 || static_cast<std::size_t>(a.shape(0)) != n)
    throw py::value_error(std::string(name) + ": expected " + std::to_string(n) + " values, got shape (" +
                          std::to_string(a.ndim() ? a.shape(0) : 0) + ")");
  return a.data();
}

controller::Plane plane_of(const std::string& name) {
  if (name == "lateral") return controller::Plane::kLateral;
  if (name == "dorsal") return controller::Plane::kDorsal;
  throw py::value_error("plane: expected 'lateral' or 'dorsal', got '" + name + "'");
}

/// The controller: ControllerLoop (the component's and the trials' step) built from parameters.
class Controller {
 public:
  Controller(const std::vector<std::string>& files, const py::dict& kwargs, const std::vector<std::string>& overrides,
             const std::string& fqn)
      : setup_(build([&] {
          return controller::controller_setup_from(runtime::Parameters::load(
              controller::declare_controller_parameters(), found(files), fqn, overrides_of(kwargs, overrides)));
        })),
        loop_(setup_),
        n_(static_cast<std::size_t>(setup_.params.module_count)) {}

  /// One step at joint-state stamp `t` (s): the gait time it gives, then the set points. With a
  /// Traverse goal running, `pose` (t s, x m, y m, heading rad, in the goal's frame) advances it
  /// and its command drives the gait, as the component's action does on its odometry.
  Array step(double t, const Array& q, const Array& tau, const std::optional<std::vector<double>>& pose) {
    const double* position = checked(q, n_, "q");
    const double* effort = checked(tau, n_, "tau");
    const std::optional<double> gait_time = loop_.take_joint_state(t, position, n_, effort, n_, false);
    if (!gait_time)
      throw py::value_error("joint state refused: stamp " + std::to_string(t) +
                            " s is before the last step or more than max_stamp_step ahead, or a value is not finite");
    std::optional<controller::TeleopCommand> command;
    if (goal_ && last_.outcome == controller::TraverseOutcome::kRunning) {
      if (!pose) throw py::value_error("a Traverse goal runs: step() needs pose=(t, x, y, heading)");
      last_ = goal_->update(planar(*pose));
      command = last_.command;  // zero once ended: the teleop ramps the gait to a stop
    }
    if (loop_.update(*gait_time, position, effort, command) != controller::StepStatus::kOk)
      throw py::value_error("the controller refused the joint state at t = " + std::to_string(t));
    return vector_array(loop_.core().setpoints());
  }

  py::dict windows(const std::string& plane) const {
    const auto& w = loop_.core().windows(plane_of(plane));
    std::vector<double> left, right, amplitude, absition, presence;
    std::vector<int> mode;
    for (std::size_t j = 0; j < w.size(); ++j) {
      left.push_back(w[j].s_left);
      right.push_back(w[j].s_right);
      amplitude.push_back(w[j].amplitude);
      absition.push_back(w[j].absition);
      presence.push_back(w[j].presence);
      mode.push_back(static_cast<int>(w[j].mode));
    }
    py::dict d;
    d["s_left"] = doubles(left);
    d["s_right"] = doubles(right);
    d["amplitude"] = doubles(amplitude);
    d["absition"] = doubles(absition);
    d["presence"] = doubles(presence);
    d["mode"] = py::array_t<int>(static_cast<py::ssize_t>(mode.size()), mode.data());
    return d;
  }

  py::dict regions(const std::string& plane) const {
    const controller::Plane p = plane_of(plane);
    std::vector<double> deviation, absition, offset;
    std::vector<int> mode;
    for (int r = 0; r < loop_.core().region_count(); ++r) {
      const auto& region = loop_.core().region(p, r);
      deviation.push_back(region.deviation);
      absition.push_back(region.absition);
      offset.push_back(region.friction_offset);
      mode.push_back(static_cast<int>(region.mode));
    }
    py::dict d;
    d["deviation"] = doubles(deviation);
    d["absition"] = doubles(absition);
    d["friction_offset"] = doubles(offset);
    d["mode"] = py::array_t<int>(static_cast<py::ssize_t>(mode.size()), mode.data());
    return d;
  }

  std::string strategy() const { return std::string(controller::to_string(loop_.core().params().strategy)); }
  void set_strategy(const std::string& name) {
    if (const std::string why = loop_.apply_live_parameters({{"strategy", name}}); !why.empty())
      throw py::value_error(why);
  }
  /// Live parameter changes, as set_parameters makes them (strategy, gait, the planes' gait fields).
  void set_parameters(const py::dict& kwargs) {
    std::map<std::string, runtime::ParameterValue> changes;
    for (const auto& [key, value] : kwargs) {
      if (py::isinstance<py::bool_>(value))
        changes[key.cast<std::string>()] = value.cast<bool>();
      else if (py::isinstance<py::float_>(value) || py::isinstance<py::int_>(value))
        changes[key.cast<std::string>()] = value.cast<double>();
      else
        changes[key.cast<std::string>()] = value.cast<std::string>();
    }
    if (const std::string why = loop_.apply_live_parameters(changes); !why.empty()) throw py::value_error(why);
  }
  /// A teleop command (cmd_vel's linear.x, linear.y m/s and angular.z rad/s), clamped to the limits.
  bool teleop(double vx, double vy, double wz) {
    const auto taken = loop_.take_teleop_command({vx, vy, wz});
    if (!taken.refused.empty()) throw py::value_error("cmd_vel refused: " + taken.refused);
    return taken.clamped;
  }
  /// Starts a Traverse goal (traverse_goal.hpp, the controller's traverse.* and teleop.*
  /// parameters) at `pose`; a newer one replaces it, as a preempting action goal does.
  void traverse(double x, double y, bool relative, double tolerance, double timeout, const std::vector<double>& pose) {
    const controller::TraverseRequest request{{x, y}, relative, tolerance, timeout};
    if (const std::string why = controller::traverse_request_error(request); !why.empty()) throw py::value_error(why);
    goal_.emplace(request, setup_.settings.traverse, setup_.settings.teleop, planar(pose));
    last_ = {};
  }
  /// The goal's state: outcome (running, reached, jammed, timed_out), distance_remaining (m),
  /// progress, heading_error (rad), distance_travelled (m), elapsed (s); None without a goal.
  std::optional<py::dict> goal() const {
    if (!goal_) return std::nullopt;
    py::dict d;
    d["outcome"] = std::string(controller::to_string(last_.outcome));
    d["distance_remaining"] = last_.distance_remaining;
    d["progress"] = last_.progress;
    d["heading_error"] = last_.heading_error;
    d["distance_travelled"] = last_.distance_travelled;
    d["elapsed"] = last_.elapsed;
    d["target"] = py::make_tuple(goal_->target().x(), goal_->target().y());
    return d;
  }
  bool calibrating() const { return loop_.core().calibrating(); }
  double friction_offset(const std::string& plane) const { return loop_.core().friction_offset(plane_of(plane)); }
  std::string gait() const { return loop_.gait_name(); }
  int module_count() const { return static_cast<int>(n_); }

 private:
  controller::ControllerSetup setup_;
  controller::ControllerLoop loop_;
  std::size_t n_;
  static controller::PlanarPose planar(const std::vector<double>& p) {
    if (p.size() != 4) throw py::value_error("pose: expected (t, x, y, heading)");
    return controller::PlanarPose{p[0], {p[1], p[2]}, p[3], 0.0};
  }
  std::optional<controller::TraverseGoal> goal_;  // traverse()'s, driven by step()'s pose
  controller::TraverseGoal::Step last_;
};

/// The simulator with the HAL core in front of it, as in the trials: the HAL's joint states out,
/// joint set points in (through the HAL's limits), one control period of physics per advance().
class Simulator {
 public:
  Simulator(const std::vector<std::string>& sim_files, const py::dict& sim_kwargs,
            const std::vector<std::string>& sim_overrides, const std::vector<std::string>& hal_files,
            const py::dict& hal_kwargs, const std::vector<std::string>& hal_overrides)
      : sim_setup_(build([&] {
          return sim::simulator_setup_from(runtime::Parameters::load(sim::declare_simulator_parameters(),
                                                                     found(sim_files), "/snake/sim",
                                                                     overrides_of(sim_kwargs, sim_overrides)));
        })),
        hal_setup_(build([&] {
          return hal::hal_setup_from(runtime::Parameters::load(hal::declare_hal_parameters(), found(hal_files),
                                                               "/snake/hal", overrides_of(hal_kwargs, hal_overrides)));
        })),
        simulator_(build([&] { return std::make_unique<sim::SnakeSimulator>(sim_setup_.world, sim_setup_.params); })),
        hal_(hal_setup_.calibration, hal_setup_.settings.core) {
    hal_.reset(0.0);
    hal_.set_active(true, 0.0);
  }

  /// The HAL's joint state now: (stamp s, positions rad, efforts N·m).
  py::tuple joint_state() {
    simulator_->sample_feedback(feedback_);
    std::string error;
    std::optional<modules::CommandFrame> immediate;
    if (!hal_.on_feedback(feedback_, simulator_->time(), states_, error, immediate))
      throw py::value_error("HAL refused the feedback: " + error);
    return py::make_tuple(runtime::to_seconds(runtime::from_ns(states_.stamp_ns)), doubles(states_.position),
                          doubles(states_.effort));
  }

  /// Set points (rad, head to tail) for the joint state last read, through the HAL to the modules.
  void command(const Array& setpoints) {
    const double* p = checked(setpoints, states_.position.size(), "setpoints");
    command_values_.assign(p, p + states_.position.size());
    if (hal_.on_command(states_.stamp_ns, command_values_, {}, simulator_->time(), command_) ==
        hal::CommandResult::kForwarded)
      simulator_->apply_commands(command_.modules);
  }

  /// One control period (steps_per_period physics steps), without the GIL.
  void advance() {
    py::gil_scoped_release release;
    for (int k = 0; k < sim_setup_.steps_per_period; ++k) simulator_->step();
  }

  /// A new start and noise draw: the world rebuilt with start_seed (a random start over the same
  /// obstacles) and noise_seed (-1: keep), the HAL reset; sim time back to 0.
  void reset(long long start_seed, long long noise_seed) {
    if (start_seed >= 0) {
      sim_setup_.world.start.random = true;
      sim_setup_.world.start.seed = static_cast<std::uint64_t>(start_seed);
    }
    if (noise_seed >= 0) sim_setup_.params.noise_seed = static_cast<std::uint64_t>(noise_seed);
    {
      py::gil_scoped_release release;
      simulator_ = build([&] { return std::make_unique<sim::SnakeSimulator>(sim_setup_.world, sim_setup_.params); });
    }
    hal_ = hal::HalCore(hal_setup_.calibration, hal_setup_.settings.core);
    hal_.reset(0.0);
    hal_.set_active(true, 0.0);
  }
  double time() const { return simulator_->time(); }
  double control_period() const { return sim_setup_.settings.control_period; }
  py::dict body() const {
    const sim::BodyTruth truth = simulator_->body();
    Array links({static_cast<py::ssize_t>(truth.link_positions.size()), py::ssize_t{3}});
    for (std::size_t i = 0; i < truth.link_positions.size(); ++i)
      for (int k = 0; k < 3; ++k) links.mutable_at(static_cast<py::ssize_t>(i), k) = truth.link_positions[i][k];
    Array orientations({static_cast<py::ssize_t>(truth.link_orientations.size()), py::ssize_t{4}});
    for (std::size_t i = 0; i < truth.link_orientations.size(); ++i)
      for (int k = 0; k < 4; ++k)
        orientations.mutable_at(static_cast<py::ssize_t>(i), k) = truth.link_orientations[i][k];
    py::dict d;
    d["time"] = simulator_->time();
    d["centre"] = vector_array(truth.geometric_center);
    d["orientations"] = orientations;
    d["velocity"] = vector_array(truth.center_velocity);
    d["links"] = links;
    d["contacts"] = truth.contact_count;
    d["self_contacts"] = simulator_->self_contact_count();
    return d;
  }
  py::dict start() const {
    py::dict d;
    d["x"] = simulator_->start().x;
    d["y"] = simulator_->start().y;
    d["heading"] = simulator_->start().heading;
    return d;
  }
  int module_count() const { return simulator_->module_count(); }

 private:
  sim::SimulatorSetup sim_setup_;
  hal::HalSetup hal_setup_;
  std::unique_ptr<sim::SnakeSimulator> simulator_;
  hal::HalCore hal_;
  modules::FeedbackFrame feedback_;
  hal::JointStates states_;
  modules::CommandFrame command_;
  std::vector<double> command_values_;
};

py::dict trial_dict(const experiment::TrialResult& r) {
  py::dict d;
  d["index"] = r.spec.index;
  d["strategy"] = std::string(controller::to_string(r.spec.strategy));
  d["pose"] = r.spec.pose;
  d["trial"] = r.spec.trial;
  d["error"] = r.error;
  d["displacement"] = r.metrics.displacement;
  d["mean_velocity"] = r.metrics.mean_velocity;
  d["path_length"] = r.metrics.path_length;
  d["jams"] = r.metrics.jams;
  d["mode_switches"] = r.mode_switches;
  d["time_nc"] = r.mode_time[0];
  d["time_pdc"] = r.mode_time[1];
  d["time_ndc"] = r.mode_time[2];
  d["self_contact_time"] = r.self_contact_time;
  d["odometry_position_error"] = r.odometry.position_error;
  d["sim_seconds"] = r.sim_seconds;
  d["wall_seconds"] = r.wall_seconds;
  Array trajectory({static_cast<py::ssize_t>(r.trajectory.size()), py::ssize_t{4}});
  for (std::size_t i = 0; i < r.trajectory.size(); ++i) {
    const auto& s = r.trajectory[i];
    const double row[4] = {s.t, s.x, s.y, s.z};
    for (int k = 0; k < 4; ++k) trajectory.mutable_at(static_cast<py::ssize_t>(i), k) = row[k];
  }
  d["trajectory"] = trajectory;  // t, x, y, z of the geometric centre
  d["amplitude_trace"] = doubles(r.amplitude_trace);
  return d;
}

/// An experiment file: its plan, its nodes' parameters per trial, its in-process trials.
class Experiment {
 public:
  Experiment(const std::string& file, const std::string& calibration_dir, const py::dict& options) {
    experiment::StudyOptions o;
    o.file = file;
    if (options.contains("duration")) o.duration = options["duration"].cast<double>();
    if (options.contains("poses")) o.poses = options["poses"].cast<int>();
    if (options.contains("trials")) o.trials = options["trials"].cast<int>();
    if (options.contains("strategies")) o.strategies = options["strategies"].cast<std::string>();
    config_ = build([&] { return experiment::resolve_study(o); });
    if (config_.calibration.enabled && !calibration_dir.empty()) {
      py::gil_scoped_release release;
      build([&] {
        experiment::calibrate_study(config_, calibration_dir);
        return 0;
      });
    }
    plan_ = experiment::trial_plan(config_);
  }

  py::list plan() const {
    py::list out;
    for (const auto& t : plan_) {
      py::dict d;
      d["index"] = t.index;
      d["strategy"] = std::string(controller::to_string(t.strategy));
      d["pose"] = t.pose;
      d["trial"] = t.trial;
      out.append(d);
    }
    return out;
  }
  /// (fqn, files, overrides) of node `executable` in trial `index`.
  py::tuple node_parameters(int index, const std::string& executable) const {
    const experiment::NodeParameters n =
        build([&] { return experiment::trial_node_parameters(config_, spec(index), executable); });
    return py::make_tuple(n.fqn, n.files, n.overrides);
  }
  double duration() const { return config_.duration; }
  double sample_period() const { return config_.sample_period; }
  py::dict run_trial(int index) const {
    const experiment::TrialSpec t = spec(index);
    experiment::TrialResult r;
    {
      py::gil_scoped_release release;
      r = experiment::run_trial_in_process(config_, t);
    }
    if (!r.error.empty()) throw py::value_error("trial " + experiment::trial_label(t) + ": " + r.error);
    return trial_dict(r);
  }

 private:
  const experiment::TrialSpec& spec(int index) const {
    if (index < 0 || index >= static_cast<int>(plan_.size()))
      throw py::index_error("trial " + std::to_string(index) + ": the plan has " + std::to_string(plan_.size()));
    return plan_[static_cast<std::size_t>(index)];
  }
  experiment::ExperimentConfig config_;
  std::vector<experiment::TrialSpec> plan_;
};

/// A study as snake_experiment runs it (calibration, worker processes, the folder); its exit code.
int run_study(const std::string& file, const std::string& folder, int jobs, const py::dict& options) {
  experiment::StudyRunOptions o;
  o.study.file = file;
  o.exact = folder;
  o.jobs = jobs;
  o.plots = false;
  if (options.contains("duration")) o.study.duration = options["duration"].cast<double>();
  if (options.contains("poses")) o.study.poses = options["poses"].cast<int>();
  if (options.contains("trials")) o.study.trials = options["trials"].cast<int>();
  if (options.contains("strategies")) o.study.strategies = options["strategies"].cast<std::string>();
  py::gil_scoped_release release;
  return build([&] { return experiment::run_study(o); });
}

}  // namespace

PYBIND11_MODULE(_snake_dc, m) {
  m.doc() = "snake_dc's controller, simulator and experiment harness (the C++ ones), from Python";
  m.def("_set_executable_dir", &runtime::set_executable_dir, py::arg("dir"),
        "Where snake_dc's programs are (<prefix>/bin): __init__ sets it from the package's place");

  py::class_<Controller>(m, "Controller",
                         "The directional-compliance controller's per-step logic (ControllerLoop), built "
                         "from parameter files and keyword overrides named as the controller's parameters")
      .def(py::init<const std::vector<std::string>&, const py::dict&, const std::vector<std::string>&,
                    const std::string&>(),
           py::arg("files") = std::vector<std::string>{}, py::arg("parameters") = py::dict(),
           py::arg("overrides") = std::vector<std::string>{}, py::arg("fqn") = "/snake/controller",
           "files: parameter files (a path, or one under config/); parameters: {name: value}; overrides: "
           "['name:=value'] (as snake_launch's -p), applied before `parameters`")
      .def("step", &Controller::step, py::arg("t"), py::arg("q"), py::arg("tau"), py::arg("pose") = py::none(),
           "One control step at joint-state stamp t (s) with joint angles q (rad) and SEA efforts tau "
           "(N·m, external torque = -tau); returns the position set points (rad). pose=(t s, x m, y m, "
           "heading rad) drives a Traverse goal")
      .def("traverse", &Controller::traverse, py::arg("x"), py::arg("y"), py::arg("relative") = false,
           py::arg("tolerance") = 0.1, py::arg("timeout") = 0.0, py::arg("pose"),
           "Starts a Traverse goal to (x, y) m (relative: in the body's frame at `pose`), tolerance m, "
           "timeout s (0 none); pose=(t, x, y, heading)")
      .def("goal", &Controller::goal, "The Traverse goal's state (outcome, distance_remaining m, ...) or None")
      .def("windows", &Controller::windows, py::arg("plane") = "lateral",
           "The activation windows: s_left, s_right (body lengths), amplitude (rad), absition (rad·s), "
           "presence, mode (0 NC, 1 PDC, 2 NDC)")
      .def("regions", &Controller::regions, py::arg("plane") = "lateral",
           "The body regions: deviation, absition (rad·s), friction_offset (rad), mode")
      .def_property("strategy", &Controller::strategy, &Controller::set_strategy, "nc | pdc | ndc | ds | ds_pdc")
      .def("set_parameters", &Controller::set_parameters,
           "Live changes (strategy, gait, the planes' gait fields), checked whole as set_parameters does")
      .def("teleop", &Controller::teleop, py::arg("linear_x"), py::arg("linear_y") = 0.0, py::arg("angular_z") = 0.0,
           "A cmd_vel (m/s, m/s, rad/s); True when it was clamped to the teleop limits")
      .def_property_readonly("calibrating", &Controller::calibrating)
      .def("friction_offset", &Controller::friction_offset, py::arg("plane") = "lateral", "rad")
      .def_property_readonly("gait", &Controller::gait)
      .def_property_readonly("module_count", &Controller::module_count);

  py::class_<Simulator>(m, "Simulator",
                        "The DART simulator behind the HAL core (as in the in-process trials), built from "
                        "the simulator's and the HAL's parameters")
      .def(py::init<const std::vector<std::string>&, const py::dict&, const std::vector<std::string>&,
                    const std::vector<std::string>&, const py::dict&, const std::vector<std::string>&>(),
           py::arg("files") = std::vector<std::string>{}, py::arg("parameters") = py::dict(),
           py::arg("overrides") = std::vector<std::string>{}, py::arg("hal_files") = std::vector<std::string>{},
           py::arg("hal_parameters") = py::dict(), py::arg("hal_overrides") = std::vector<std::string>{})
      .def("joint_state", &Simulator::joint_state, "(stamp s, positions rad, efforts N·m) as the HAL reports them")
      .def("command", &Simulator::command, py::arg("setpoints"),
           "Position set points (rad) answering the last joint state, through the HAL's limits")
      .def("advance", &Simulator::advance, "One control period of physics (the GIL released)")
      .def("reset", &Simulator::reset, py::arg("start_seed") = -1, py::arg("noise_seed") = -1,
           "The world rebuilt: a random start drawn from start_seed over the same obstacles, sensor noise "
           "from noise_seed (-1: keep either); sim time 0; deterministic as in C++")
      .def_property_readonly("time", &Simulator::time, "sim time, s")
      .def_property_readonly("control_period", &Simulator::control_period, "s")
      .def("body", &Simulator::body,
           "The body's truth: centre, velocity, links (N x 3, m), orientations (N x 4, x y z w), "
           "contacts, self_contacts")
      .def("start", &Simulator::start, "The start pose used (head): x, y (m), heading (rad)")
      .def_property_readonly("module_count", &Simulator::module_count);

  py::class_<Experiment>(m, "Experiment",
                         "An experiment file (config/experiments/*.yaml): its plan and its in-process trials; "
                         "with calibration_dir, its open-ground calibration runs first, as snake_experiment's")
      .def(py::init<const std::string&, const std::string&, const py::dict&>(), py::arg("file"),
           py::arg("calibration_dir") = "", py::arg("options") = py::dict())
      .def("plan", &Experiment::plan)
      .def("node_parameters", &Experiment::node_parameters, py::arg("index"), py::arg("executable"),
           "(fqn, files, overrides) node `executable` (snake_sim, snake_hal, snake_controller) reads in trial index")
      .def_property_readonly("duration", &Experiment::duration, "s of sim time per trial")
      .def_property_readonly("sample_period", &Experiment::sample_period, "s between trajectory samples")
      .def("run_trial", &Experiment::run_trial, py::arg("index"),
           "Trial `index` in-process (the GIL released): its record and trajectory (t, x, y, z)");

  m.def("run_study", &run_study, py::arg("file"), py::arg("folder"), py::arg("jobs") = 2,
        py::arg("options") = py::dict(),
        "A study as snake_experiment runs it, in worker processes, into `folder` (trials.csv, records/); "
        "0, or 1 when a trial failed");
}
