// snake_launch: brings up the simulator, HAL and controller, drives their lifecycles, records the
// run and summarises it.
//   snake_launch LAUNCH.yaml [--duration S] [--single-process] [--output DIR] [--no-plots]
//                [--namespace NS] [-p NODE:key:=value]...   (--help lists them)
// Nodes are configured in file order and activated in reverse (controller, HAL, simulator), so
// physics starts only when everything listens. Ctrl-C or the end of --duration (sim time)
// deactivates and shuts everything down. A node that fails to configure stops the launch with
// its error. Output: runs/<timestamp>/ with params/, logs/, *.csv, summary.json and plots.
#include <signal.h>
#include <sys/wait.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

#include "lifecycle_msgs/srv/ChangeStatePubSubTypes.h"
#include "sensor_msgs/msg/JointStatePubSubTypes.h"
#include "snake_dc/controller/controller_component.hpp"
#include "snake_dc/hal/hal_component.hpp"
#include "snake_dc/launch/component_executables.hpp"
#include "snake_dc/launch/launch_spec.hpp"
#include "snake_dc/launch/run_summary.hpp"
#include "snake_dc/runtime/command_line.hpp"
#include "snake_dc/runtime/child_process.hpp"
#include "snake_dc/runtime/component_main.hpp"
#include "snake_dc/runtime/config_files.hpp"
#include "snake_dc/runtime/service.hpp"
#include "snake_dc/runtime/time_conversions.hpp"
#include "snake_dc/sim/simulator_component.hpp"
#include "snake_msgs/msg/BodyStatePubSubTypes.h"
#include "snake_msgs/msg/ControllerStatePubSubTypes.h"
#include "snake_msgs/msg/HalDiagnosticsPubSubTypes.h"
#include "snake_msgs/msg/JointCommandPubSubTypes.h"

namespace fs = std::filesystem;
using namespace snake_dc;
using namespace snake_dc::runtime;
using Clock = std::chrono::steady_clock;

namespace {

std::atomic<bool> g_stop{false};

using launch::LaunchSpec;
using launch::NodeSpec;

[[noreturn]] void fail(const std::string& message) {
  std::cerr << "snake_launch: " << message << std::endl;
  std::exit(1);
}

LaunchSpec load_launch(const std::string& path) {
  try {
    return launch::load_launch_spec(path);
  } catch (const launch::LaunchSpecError& e) {
    fail(e.what());
  }
}

using ChangeStateClient =
    ServiceClient<lifecycle_msgs::srv::ChangeState_RequestPubSubType, lifecycle_msgs::srv::ChangeState_ResponsePubSubType>;

/// A component: a child process, or an in-process node.
struct RunningNode {
  NodeSpec spec;
  pid_t pid = -1;
  std::string log;
  std::unique_ptr<LifecycleNode> local;
  // One client per node for the whole run: endpoints created at shutdown time, under full
  // traffic, raced discovery and lost a request (seen in CI).
  std::unique_ptr<ChangeStateClient> change_state;
};

struct Recorder {
  std::mutex mutex;
  std::ofstream joint_states, joint_commands, controller_state, regions, ground_truth;
  double sim_time = 0.0;
  bool have_start = false;
  Eigen::Vector3d start = Eigen::Vector3d::Zero(), last = Eigen::Vector3d::Zero();
  double path_length = 0.0;
  double last_controller_time = -1.0;
  std::map<std::string, double> mode_seconds;  // "lateral.NC" -> window-seconds
  std::map<std::uint32_t, std::uint8_t> last_mode;         // per window (window frame)
  std::map<std::uint32_t, std::uint8_t> last_region_mode;  // per region (region frame)
  int mode_switches = 0;
  int dc_episodes = 0;  // entries from NC into PDC or NDC (regions or windows, as the frame keeps them)
  std::string modes_now;
  std::uint32_t rejected_states = 0;
  snake_msgs::msg::HalDiagnostics hal;
  bool have_hal = false;
  std::uint64_t samples = 0;
};

const char* kModeNames[] = {"NC", "PDC", "NDC"};


}  // namespace

int main(int argc, char** argv) {
  block_termination_signals();
  std::string launch_file;
  double duration_override = -1.0;
  bool single = false, no_plots = false;
  std::string output_override, namespace_override;
  std::vector<std::string> node_overrides;
  CLI::App app("Brings up the launch file's components, drives their lifecycles, records the run "
               "(CSV, summary.json, plots) and shuts them down at the end of --duration or on Ctrl-C.",
               "snake_launch");
  app.add_option("launch_file", launch_file, "Launch file (a path, or one under config/: launch/peg_array_demo.yaml)")
      ->required();
  app.add_option("--duration", duration_override, "Seconds of sim time (0: until Ctrl-C); overrides the file's")
      ->check(CLI::NonNegativeNumber);
  app.add_flag("--single-process", single, "Run the components as threads of this process");
  app.add_option("--output", output_override, "Folder for the run folder (default: the file's output_dir)");
  app.add_flag("--no-plots", no_plots, "Skip plot_run.py");
  app.add_option("--namespace", namespace_override, "Namespace of every node (default: the file's)");
  app.add_option("-p,--param", node_overrides, "Parameter override NODE:key:=value (repeatable)")
      ->allow_extra_args(false);
  if (auto code = parse_command_line(app, argc, argv)) return *code;
  std::map<std::string, std::vector<std::string>> overrides;
  for (const auto& v : node_overrides) {
    const auto colon = v.find(':');
    if (colon == std::string::npos || v.find(":=") == colon || v.find(":=") == std::string::npos) {
      std::cerr << "snake_launch: -p: expected NODE:key:=value, got '" << v << "'\n" << usage_line(app) << "\n";
      return kUsageExitCode;
    }
    overrides[v.substr(0, colon)].push_back(v.substr(colon + 1));
  }
  const std::string found = find_config_file(launch_file);
  if (found.empty()) fail("launch file '" + launch_file + "' not found");
  LaunchSpec spec = load_launch(found);
  if (duration_override >= 0) spec.duration = duration_override;
  if (single) spec.single_process = true;
  if (no_plots) spec.plots = false;
  if (!output_override.empty()) spec.output_dir = output_override;
  if (!namespace_override.empty()) spec.ns = namespace_override;
  for (const auto& [node, list] : overrides)
    if (!spec.node_named(node)) fail("-p: no node '" + node + "' in " + found);
  for (auto& n : spec.nodes) n.overrides = overrides[n.name];

  // Run folder.
  char stamp[32];
  const std::time_t now = std::time(nullptr);
  std::strftime(stamp, sizeof(stamp), "%Y%m%d-%H%M%S", std::localtime(&now));
  fs::path run_dir = fs::path(spec.output_dir) / (std::string(stamp) + "-" + spec.name);
  for (int k = 1; fs::exists(run_dir); ++k) run_dir = fs::path(spec.output_dir) / (std::string(stamp) + "-" + spec.name + "-" + std::to_string(k));
  fs::create_directories(run_dir / "params");
  fs::create_directories(run_dir / "logs");
  fs::copy_file(found, run_dir / "params" / "launch.yaml");
  for (const auto& n : spec.nodes)
    for (const auto& p : n.params) fs::copy_file(p, run_dir / "params" / (n.name + "_" + fs::path(p).filename().string()), fs::copy_options::overwrite_existing);
  std::cout << "snake_launch: " << spec.name << " -> " << run_dir.string() << " ("
            << (spec.single_process ? "single process" : "one process per component") << ")" << std::endl;

  // Start the components.
  std::vector<RunningNode> nodes;
  for (const auto& n : spec.nodes) {
    RunningNode r;
    r.spec = n;
    LifecycleNode::Options options{n.name, spec.ns, n.params, n.overrides};
    if (spec.single_process) {
      if (n.executable == "snake_sim") r.local = std::make_unique<sim::SimulatorComponent>(options);
      else if (n.executable == "snake_hal") r.local = std::make_unique<hal::HalComponent>(options);
      else if (n.executable == "snake_controller") r.local = std::make_unique<controller::ControllerComponent>(options);
      else fail("single_process: unknown component executable '" + n.executable + "'");
    } else {
      std::vector<std::string> args = {launch::find_component_executable(n.executable), "--name", n.name, "--namespace", spec.ns};
      for (const auto& p : n.params) args.insert(args.end(), {"--params", p});
      for (const auto& o : n.overrides) args.insert(args.end(), {"-p", o});
      r.log = (run_dir / "logs" / (n.name + ".log")).string();
      r.pid = spawn_process(args, r.log);
      if (r.pid < 0) fail("cannot start " + args[0]);
    }
    nodes.push_back(std::move(r));
  }

  DdsParticipant participant(normalize_namespace(spec.ns) + "/snake_launch");
  auto shutdown_all = [&](int code) {
    for (auto it = nodes.rbegin(); it != nodes.rend(); ++it) {
      if (it->local) it->local->stop();
      else if (it->pid > 0) kill(it->pid, SIGTERM);
    }
    for (auto& n : nodes) {
      if (n.pid <= 0) continue;
      int status = 0;
      for (int k = 0; k < 100 && waitpid(n.pid, &status, WNOHANG) == 0; ++k) std::this_thread::sleep_for(std::chrono::milliseconds(50));
      if (waitpid(n.pid, &status, WNOHANG) == 0) {
        kill(n.pid, SIGKILL);
        waitpid(n.pid, &status, 0);
        std::cerr << "snake_launch: " << n.spec.name << " did not stop within 5 s: killed" << std::endl;
      }
    }
    for (auto& n : nodes) {
      n.change_state.reset();
      n.local.reset();
    }
    return code;
  };
  auto node_error = [&](const RunningNode& n) {
    if (n.local) return n.local->last_error();
    std::ifstream in(n.log);
    std::string line, errors;
    while (std::getline(in, line))
      if (line.find("[ERROR]") != std::string::npos) errors += line.substr(line.find("]: ") + 3) + "\n";
    return errors.empty() ? std::string("(see ") + n.log + ")" : errors;
  };
  for (auto& n : nodes)
    if (!n.local) n.change_state = std::make_unique<ChangeStateClient>(participant, node_fqn(spec.ns, n.spec.name) + "/change_state");
  auto transition = [&](RunningNode& n, Transition t) -> bool {
    if (n.local) {
      const auto r = n.local->trigger(t);
      return r.accepted && r.callback_return == CallbackReturn::kSuccess;
    }
    if (!n.change_state->wait_for_service(std::chrono::milliseconds(10000))) return false;
    lifecycle_msgs::srv::ChangeState_Request request;
    request.transition().id(static_cast<std::uint8_t>(t));
    // Configure may load a world; deactivation must not hold up shutdown (SIGTERM follows).
    const auto timeout = t == Transition::kDeactivate ? std::chrono::milliseconds(5000) : std::chrono::milliseconds(120000);
    auto reply = n.change_state->call(request, timeout);
    if (!reply) std::cerr << "snake_launch: no reply from " << n.spec.name << " to " << label(t) << std::endl;
    return reply && reply->success();
  };

  // Recording.
  Recorder rec;
  rec.joint_states.open(run_dir / "joint_states.csv");
  rec.joint_commands.open(run_dir / "joint_commands.csv");
  rec.controller_state.open(run_dir / "controller_state.csv");
  rec.regions.open(run_dir / "regions.csv");
  rec.ground_truth.open(run_dir / "ground_truth.csv");
  rec.ground_truth << std::setprecision(17);  // full precision: trajectories are compared across runs
  rec.joint_states << "t";
  rec.joint_commands << "t";
  for (int i = 0; i < 16; ++i) {
    rec.joint_states << ",q" << i;
    rec.joint_commands << ",q" << i;
  }
  for (int i = 0; i < 16; ++i) rec.joint_states << ",effort" << i;
  rec.joint_states << "\n";
  rec.joint_commands << "\n";
  rec.controller_state << "t,strategy,holding,plane,window,s_left,s_right,nominal,amplitude,rate,force,absition,mode\n";
  rec.regions << "t,frame,plane,region,s_begin,s_end,deviation,friction_offset,absition,mode\n";
  rec.ground_truth << "t,cx,cy,cz,vx,vy,contacts";
  for (int i = 0; i < 17; ++i) rec.ground_truth << ",x" << i << ",y" << i;
  rec.ground_truth << "\n";
  const std::string ns = normalize_namespace(spec.ns);
  Subscription<sensor_msgs::msg::JointStatePubSubType> js_sub(participant, topic_to_dds(ns + "/joint_states"), QosProfile::sensor_data(),
      [&](const sensor_msgs::msg::JointState& m, const auto&) {
        std::lock_guard<std::mutex> lock(rec.mutex);
        rec.joint_states << to_seconds(m.header().stamp());
        for (double v : m.position()) rec.joint_states << "," << v;
        for (double v : m.effort()) rec.joint_states << "," << v;
        rec.joint_states << "\n";
      });
  Subscription<snake_msgs::msg::JointCommandPubSubType> jc_sub(participant, topic_to_dds(ns + "/joint_commands"), QosProfile::sensor_data(),
      [&](const snake_msgs::msg::JointCommand& m, const auto&) {
        std::lock_guard<std::mutex> lock(rec.mutex);
        rec.joint_commands << to_seconds(m.header().stamp());
        for (double v : m.position()) rec.joint_commands << "," << v;
        rec.joint_commands << "\n";
      });
  Subscription<snake_msgs::msg::ControllerStatePubSubType> cs_sub(participant, topic_to_dds(ns + "/controller_state"), QosProfile::sensor_data(),
      [&](const snake_msgs::msg::ControllerState& m, const auto&) {
        std::lock_guard<std::mutex> lock(rec.mutex);
        const double t = to_seconds(m.header().stamp());
        const double dt = rec.last_controller_time >= 0 ? t - rec.last_controller_time : 0.0;
        rec.last_controller_time = t;
        rec.rejected_states = m.rejected_joint_states();
        std::string modes;
        for (const auto& [plane, state] : {std::pair{"lateral", &m.lateral()}, std::pair{"dorsal", &m.dorsal()}}) {
          if (state->windows().empty()) continue;
          // In the region frame the modes live on the regions: a window crossing into a region of
          // another mode is no switch.
          const bool by_region = state->absition_frame() == "region";
          for (std::size_t r = 0; r < state->regions().size(); ++r) {
            const auto& g = state->regions()[r];
            const std::uint8_t mode = g.mode() < 3 ? g.mode() : 0;
            rec.regions << t << "," << state->absition_frame() << "," << plane << "," << r << "," << g.s_begin() << ","
                        << g.s_end() << "," << g.deviation() << "," << g.friction_offset() << "," << g.absition() << ","
                        << kModeNames[mode] << "\n";
            const std::uint32_t key = static_cast<std::uint32_t>(r) * 2u + (plane == std::string("lateral") ? 0u : 1u);
            auto it = rec.last_region_mode.find(key);
            if (by_region && it != rec.last_region_mode.end() && it->second != mode) {
              ++rec.mode_switches;
              rec.dc_episodes += it->second == 0 ? 1 : 0;
            }
            rec.last_region_mode[key] = mode;
          }
          modes += std::string(plane == std::string("lateral") ? " L[" : " D[");
          for (const auto& w : state->windows()) {
            const std::uint8_t mode = w.mode() < 3 ? w.mode() : 0;
            rec.controller_state << t << "," << m.strategy() << "," << m.holding() << "," << plane << "," << w.id() << ","
                                 << w.s_left() << "," << w.s_right() << "," << w.nominal_amplitude() << "," << w.amplitude()
                                 << "," << w.amplitude_rate() << "," << w.force() << "," << w.absition() << ","
                                 << kModeNames[mode] << "\n";
            // Only windows on the body count toward time in mode.
            const double on_body = std::clamp(std::min(w.s_right(), 1.0) - std::max(w.s_left(), 0.0), 0.0, 1.0);
            if (on_body > 0) rec.mode_seconds[std::string(plane) + "." + kModeNames[mode]] += dt;
            const std::uint32_t key = w.id() * 2u + (plane == std::string("lateral") ? 0u : 1u);
            auto it = rec.last_mode.find(key);
            if (!by_region && it != rec.last_mode.end() && it->second != mode) {
              ++rec.mode_switches;
              rec.dc_episodes += it->second == 0 ? 1 : 0;
            }
            rec.last_mode[key] = mode;
            if (on_body > 0) modes += std::string(kModeNames[mode]) + " ";
          }
          if (modes.back() == ' ') modes.pop_back();
          modes += "]";
        }
        rec.modes_now = modes;
      });
  Subscription<snake_msgs::msg::BodyStatePubSubType> gt_sub(participant, topic_to_dds(ns + "/ground_truth"), QosProfile::sensor_data(),
      [&](const snake_msgs::msg::BodyState& m, const auto&) {
        std::lock_guard<std::mutex> lock(rec.mutex);
        const double t = to_seconds(m.header().stamp());
        if (spec.duration > 0 && t > spec.duration + 1e-9) {  // past the end: not part of the run
          rec.sim_time = t;
          return;
        }
        const Eigen::Vector3d c(m.geometric_center().x(), m.geometric_center().y(), m.geometric_center().z());
        if (!rec.have_start) {
          rec.start = c;
          rec.last = c;
          rec.have_start = true;
        }
        rec.path_length += (c - rec.last).head<2>().norm();
        rec.last = c;
        rec.sim_time = t;
        ++rec.samples;
        rec.ground_truth << t << "," << c.x() << "," << c.y() << "," << c.z() << "," << m.center_velocity().x() << ","
                         << m.center_velocity().y() << "," << m.contact_count();
        for (const auto& p : m.link_poses()) rec.ground_truth << "," << p.position().x() << "," << p.position().y();
        rec.ground_truth << "\n";
      });
  Subscription<snake_msgs::msg::HalDiagnosticsPubSubType> hal_sub(participant, topic_to_dds(ns + "/hal_diagnostics"), QosProfile::sensor_data(),
      [&](const snake_msgs::msg::HalDiagnostics& m, const auto&) {
        std::lock_guard<std::mutex> lock(rec.mutex);
        rec.hal = m;
        rec.have_hal = true;
      });

  // Signals: a watcher thread turns SIGINT/SIGTERM into a stop request.
  std::thread([] {
    wait_for_termination_signal();
    g_stop = true;
  }).detach();

  for (auto& n : nodes) {
    std::cout << "snake_launch: configure " << n.spec.name << std::flush;
    if (!transition(n, Transition::kConfigure)) {
      std::cout << " FAILED" << std::endl;
      std::cerr << "snake_launch: " << n.spec.name << " failed to configure:\n" << node_error(n) << std::endl;
      return shutdown_all(1);
    }
    std::cout << " ok" << std::endl;
  }
  // The recording must see the run from t = 0: wait until it has matched every publisher.
  const auto match_deadline = Clock::now() + std::chrono::seconds(10);
  while (Clock::now() < match_deadline &&
         !(js_sub.matched() > 0 && jc_sub.matched() > 0 && cs_sub.matched() > 0 && gt_sub.matched() > 0))
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  if (!(js_sub.matched() > 0 && jc_sub.matched() > 0 && cs_sub.matched() > 0 && gt_sub.matched() > 0))
    std::cerr << "snake_launch: warning: the recorder did not discover every topic within 10 s" << std::endl;
  for (auto it = nodes.rbegin(); it != nodes.rend(); ++it) {
    if (!transition(*it, Transition::kActivate)) {
      std::cerr << "snake_launch: " << it->spec.name << " failed to activate:\n" << node_error(*it) << std::endl;
      return shutdown_all(1);
    }
  }
  std::cout << "snake_launch: all active; running " << (spec.duration > 0 ? std::to_string(spec.duration) + " s of sim time" : std::string("until Ctrl-C")) << std::endl;

  const auto wall_start = Clock::now();
  double last_print = 0.0;
  while (!g_stop) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    double t;
    {
      std::lock_guard<std::mutex> lock(rec.mutex);
      t = rec.sim_time;
      const double wall = std::chrono::duration<double>(Clock::now() - wall_start).count();
      if (wall - last_print >= 1.0) {
        last_print = wall;
        std::printf("\r  t %7.2f s | RTF %5.2f | displacement %6.3f m | modes%s        ", t, t / wall,
                    (rec.last - rec.start).head<2>().norm(), rec.modes_now.c_str());
        std::fflush(stdout);
      }
    }
    if (spec.duration > 0 && t >= spec.duration) break;
    for (auto& n : nodes) {
      int status = 0;
      if (n.pid > 0 && waitpid(n.pid, &status, WNOHANG) == n.pid) {
        std::cerr << "\nsnake_launch: " << n.spec.name << " exited unexpectedly:\n" << node_error(n) << std::endl;
        n.pid = -1;
        return shutdown_all(1);
      }
    }
  }
  const double wall_total = std::chrono::duration<double>(Clock::now() - wall_start).count();
  std::cout << "\nsnake_launch: " << (g_stop ? "interrupted" : "done") << ", deactivating" << std::endl;
  for (auto& n : nodes) transition(n, Transition::kDeactivate);  // simulator first: physics stops
  int code = shutdown_all(0);

  // Summary.
  std::lock_guard<std::mutex> lock(rec.mutex);
  rec.joint_states.close();
  rec.joint_commands.close();
  rec.controller_state.close();
  rec.regions.close();
  rec.ground_truth.close();
  const double sim_time = spec.duration > 0 ? std::min(rec.sim_time, spec.duration) : rec.sim_time;
  const Eigen::Vector3d displacement = rec.last - rec.start;
  // The summary re-reads the parameter files (they were valid: the nodes configured with them).
  const control::ControllerParams cp = [&] {
    try {
      for (const auto& n : spec.nodes)
        if (n.executable == "snake_controller")
          return controller::controller_params_from(Parameters::load(controller::declare_controller_parameters(),
                                                                     n.params, node_fqn(spec.ns, n.name), n.overrides));
    } catch (const std::exception& e) {
      std::cerr << "snake_launch: summary: " << e.what() << std::endl;
    }
    return control::ControllerParams{};
  }();
  // Obstacles for the top view: rebuilt from the simulator's world file and seed.
  std::ofstream obstacles(run_dir / "obstacles.csv");
  obstacles << "x,y,radius,sx,sy,yaw\n";
  for (const auto& n : spec.nodes) {
    if (n.executable != "snake_sim") continue;
    try {
      const auto p = Parameters::load(sim::SimulatorComponent::declare(), n.params, node_fqn(spec.ns, n.name), n.overrides);
      auto world = sim::load_world_config(find_config_file(p.get_string("world_file")));
      if (p.get_int("seed") >= 0) world.seed = static_cast<std::uint64_t>(p.get_int("seed"));
      for (const auto& o : sim::place_obstacles(world))
        obstacles << o.x << "," << o.y << "," << o.radius << "," << o.sx << "," << o.sy << "," << o.yaw << "\n";
    } catch (const std::exception& e) {
      std::cerr << "snake_launch: obstacles for the plot: " << e.what() << std::endl;
    }
  }
  obstacles.close();  // the plot script reads it
  launch::RunSummary summary;
  summary.name = spec.name;
  summary.strategy = control::to_string(cp.strategy);
  summary.sim_time_s = sim_time;
  summary.wall_time_s = wall_total;
  summary.displacement_xy_m = {displacement.x(), displacement.y()};
  summary.path_length_m = rec.path_length;
  summary.absition_frame = control::to_string(cp.absition_frame);
  summary.mode_switches = rec.mode_switches;
  summary.dc_episodes = rec.dc_episodes;
  summary.window_seconds_in_mode = rec.mode_seconds;
  summary.lateral_thresholds = {control::threshold_lower(cp.lateral), control::threshold_upper(cp.lateral)};
  summary.dorsal_thresholds = {control::threshold_lower(cp.dorsal), control::threshold_upper(cp.dorsal)};
  summary.rejected = {{"controller_joint_states", rec.rejected_states}};
  if (rec.have_hal)
    summary.rejected.insert(summary.rejected.end(), {{"hal_non_finite", rec.hal.rejected_non_finite()},
                                                     {"hal_wrong_length", rec.hal.rejected_wrong_length()},
                                                     {"hal_stale_holds", rec.hal.stale_holds()},
                                                     {"hal_clamped_position", rec.hal.clamped_position()},
                                                     {"hal_slewed", rec.hal.slewed()}});
  summary.ground_truth_samples = rec.samples;
  summary.interrupted = g_stop;
  try {
    launch::write_run_summary((run_dir / "summary.json").string(), summary);
  } catch (const std::exception& e) {
    std::cerr << "snake_launch: " << e.what() << std::endl;
    code = code == 0 ? 1 : code;
  }
  std::printf("snake_launch: displacement %.3f m in %.1f s of sim time (mean velocity %.4f m/s), RTF %.2f\n",
              summary.displacement_m(), sim_time, summary.mean_velocity_m_s(), summary.real_time_factor());
  if (spec.plots) {
    const std::string script = find_config_file("../tools/plot_run.py");
    const std::string installed = (fs::path(executable_dir()) / ".." / "share" / "snake_dc" / "tools" / "plot_run.py").string();
    const std::string plot = fs::exists(installed) ? installed : script;
    if (!plot.empty() && fs::exists(plot)) {
      const std::string cmd = "/usr/bin/python3 '" + plot + "' '" + run_dir.string() + "'";
      if (std::system(cmd.c_str()) != 0) std::cerr << "snake_launch: plotting failed (" << cmd << ")" << std::endl;
    } else {
      std::cerr << "snake_launch: plot_run.py not found; skipping plots" << std::endl;
    }
  }
  std::cout << "snake_launch: results in " << fs::absolute(run_dir).string() << "\n";
  for (const auto& f : {"summary.json", "absition.png", "regions.png", "amplitude.png", "path.png"})
    if (fs::exists(run_dir / f)) std::cout << "  " << (run_dir / f).string() << "\n";
  return code;
}
