// snake_launch: brings up the simulator, HAL and controller, drives their lifecycles, records the
// run and summarises it.
//   snake_launch LAUNCH.yaml [--duration S] [--single-process] [--output DIR] [--no-plots]
//                [--namespace NS] [-p NODE:key:=value]...   (--help lists them)
// Nodes are configured in file order and activated in reverse (controller, HAL, simulator), so
// physics starts only when everything listens. Ctrl-C or the end of --duration (sim time)
// deactivates and shuts everything down. A node that fails to configure stops the launch with
// its error. A node whose process dies, or that faults while running (enters error processing),
// ends the run with exit 1 unless it has respawn: true (a new process with --autostart; a
// faulted node driven back through configure and activate after respawn_delay, retried).
// Output: runs/<timestamp>/ with params/, logs/, *.csv (transitions.csv: every lifecycle
// event heard, with its wall time), summary.json and plots.
// The parts are the launch library's (launch_spec, node_supervisor, lifecycle_driver,
// node_state_monitor, run_recorder, run_summary); this file wires them to the command line and DDS.
#include <atomic>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <thread>

#include "sensor_msgs/msg/JointStatePubSubTypes.h"
#include "snake_dc/controller/controller_component.hpp"
#include "snake_dc/foxglove_bridge/foxglove_bridge_component.hpp"
#include "snake_dc/hal/hal_component.hpp"
#include "snake_dc/launch/bag_recorder.hpp"
#include "snake_dc/launch/launch_spec.hpp"
#include "snake_dc/launch/lifecycle_driver.hpp"
#include "snake_dc/launch/node_state_monitor.hpp"
#include "snake_dc/launch/node_supervisor.hpp"
#include "snake_dc/launch/run_recorder.hpp"
#include "snake_dc/launch/run_summary.hpp"
#include "snake_dc/runtime/child_process.hpp"
#include "snake_dc/runtime/command_line.hpp"
#include "snake_dc/runtime/component_main.hpp"
#include "snake_dc/runtime/config_files.hpp"
#include "snake_dc/runtime/ros_names.hpp"
#include "snake_dc/runtime/subscription.hpp"
#include "snake_dc/sim/simulator_component.hpp"
#include "snake_dc/video/run_video.hpp"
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

/// In-process nodes for --single-process.
std::unique_ptr<LifecycleNode> in_process_node(const NodeSpec& n, LifecycleNode::Options options) {
  if (n.executable == "snake_sim") return std::make_unique<sim::SimulatorComponent>(options);
  if (n.executable == "snake_hal") return std::make_unique<hal::HalComponent>(options);
  if (n.executable == "snake_controller") return std::make_unique<controller::ControllerComponent>(options);
  if (n.executable == "snake_foxglove_bridge") return std::make_unique<foxglove::FoxgloveBridgeComponent>(options);
  return nullptr;
}

}  // namespace

int main(int argc, char** argv) {
  block_termination_signals();
  std::string launch_file;
  double duration_override = -1.0;
  bool single = false, no_plots = false;
  std::string output_override, namespace_override;
  std::vector<std::string> node_overrides, record_topics;
  bool no_bag = false, no_video = false;
  int viewer_port = -1;
  CLI::App app(
      "Brings up the launch file's components, drives their lifecycles, records the run "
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
  app.add_option("--record", record_topics, "Topics to record into run.mcap (default: every topic)")
      ->allow_extra_args(false);
  app.add_flag("--no-bag", no_bag, "Do not write run.mcap");
  app.add_flag("--no-video", no_video, "Do not render run.mp4");
  app.add_option("--viewer", viewer_port,
                 "Also run the Foxglove bridge on this port (8765 is foxglove_bridge's): Foxglove at "
                 "ws://127.0.0.1:PORT, the live page at http://127.0.0.1:PORT/")
      ->check(CLI::Range(1, 65535))
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);  // ./run demo gives one, a user may give another
  app.add_option("-p,--param", node_overrides, "Parameter override NODE:key:=value (repeatable)")
      ->allow_extra_args(false);
  if (auto code = parse_command_line(app, argc, argv)) return *code;
  std::map<std::string, std::vector<std::string>> overrides;
  for (const auto& v : node_overrides) {
    const auto split = launch::split_node_override(v);
    if (!split) {
      std::cerr << "snake_launch: -p: expected NODE:key:=value, got '" << v << "'\n" << usage_line(app) << "\n";
      return kUsageExitCode;
    }
    overrides[split->first].push_back(split->second);
  }
  const std::string found = find_config_file(launch_file);
  if (found.empty()) fail("launch file '" + launch_file + "' not found");
  LaunchSpec spec = load_launch(found);
  if (duration_override >= 0) spec.duration = duration_override;
  if (single) spec.single_process = true;
  if (no_plots) spec.plots = false;
  if (!output_override.empty()) spec.output_dir = output_override;
  if (!namespace_override.empty()) spec.ns = namespace_override;
  if (viewer_port > 0 && !spec.node_named("foxglove_bridge"))  // first: activated last, when the rest runs
    spec.nodes.insert(spec.nodes.begin(),
                      {"foxglove_bridge", "snake_foxglove_bridge", {}, {}, 0, false, 0.0, launch::kObserverNice});
  if (viewer_port > 0) overrides["foxglove_bridge"].push_back("port:=" + std::to_string(viewer_port));
  for (const auto& [node, list] : overrides)
    if (!spec.node_named(node)) fail("-p: no node '" + node + "' in " + found);
  for (auto& n : spec.nodes) n.overrides = overrides[n.name];

  // Run folder.
  char stamp[32];
  const std::time_t now = std::time(nullptr);
  std::strftime(stamp, sizeof(stamp), "%Y%m%d-%H%M%S", std::localtime(&now));
  fs::path run_dir = fs::path(spec.output_dir) / (std::string(stamp) + "-" + spec.name);
  for (int k = 1; fs::exists(run_dir); ++k)
    run_dir = fs::path(spec.output_dir) / (std::string(stamp) + "-" + spec.name + "-" + std::to_string(k));
  fs::create_directories(run_dir / "params");
  fs::create_directories(run_dir / "logs");
  fs::copy_file(found, run_dir / "params" / "launch.yaml");
  for (const auto& n : spec.nodes)
    for (const auto& p : n.params)
      fs::copy_file(p, run_dir / "params" / (n.name + "_" + fs::path(p).filename().string()),
                    fs::copy_options::overwrite_existing);
  std::cout << "snake_launch: " << spec.name << " -> " << run_dir.string() << " ("
            << (spec.single_process ? "single process" : "one process per component") << ")" << std::endl;

  // Start the components; the run recorder sees every topic from t = 0.
  std::unique_ptr<launch::NodeSupervisor> supervisor;
  try {
    supervisor = std::make_unique<launch::NodeSupervisor>(spec, (run_dir / "logs").string(), in_process_node);
  } catch (const std::exception& e) {
    fail(e.what());
  }
  auto& nodes = supervisor->nodes();
  DdsParticipant participant(normalize_namespace(spec.ns) + "/snake_launch");
  launch::LifecycleDriver driver(participant, spec.ns, nodes);
  launch::RunRecorder recorder(run_dir.string(), spec.duration);
  std::unique_ptr<launch::BagRecorder> bag;
  // The launch's own enclave under DDS Security: the recorder is part of snake_launch.
  if (!no_bag)
    bag = std::make_unique<launch::BagRecorder>((run_dir / "run.mcap").string(), record_topics,
                                                normalize_namespace(spec.ns) + "/snake_launch");
  launch::NodeStateMonitor monitor(participant, spec.ns, nodes, (run_dir / "transitions.csv").string());
  const std::string ns = normalize_namespace(spec.ns);
  auto topic = [&](const char* name) { return topic_to_dds(ns + "/" + name); };
  Subscription<sensor_msgs::msg::JointStatePubSubType> js_sub(
      participant, topic("joint_states"), QosProfile::sensor_data(),
      [&](const auto& m, const auto&) { recorder.on_joint_states(m); });
  Subscription<snake_msgs::msg::JointCommandPubSubType> jc_sub(
      participant, topic("joint_commands"), QosProfile::sensor_data(),
      [&](const auto& m, const auto&) { recorder.on_joint_commands(m); });
  Subscription<snake_msgs::msg::ControllerStatePubSubType> cs_sub(
      participant, topic("controller_state"), QosProfile::sensor_data(),
      [&](const auto& m, const auto&) { recorder.on_controller_state(m); });
  Subscription<snake_msgs::msg::BodyStatePubSubType> gt_sub(
      participant, topic("ground_truth"), QosProfile::sensor_data(),
      [&](const auto& m, const auto&) { recorder.on_ground_truth(m); });
  Subscription<snake_msgs::msg::HalDiagnosticsPubSubType> hal_sub(
      participant, topic("hal_diagnostics"), QosProfile::sensor_data(),
      [&](const auto& m, const auto&) { recorder.on_hal_diagnostics(m); });

  // Signals: a watcher thread turns SIGINT/SIGTERM into a stop request.
  std::thread([] {
    wait_for_termination_signal();
    g_stop = true;
  }).detach();

  auto shutdown_all = [&](int code) {
    supervisor->stop_all();
    return code;
  };
  std::size_t failed = 0;
  std::string what;
  const bool up = driver.bring_up(failed, what, [&] {
    // The recording must see the run from t = 0: wait until it has matched every publisher.
    auto all_matched = [&] {
      return js_sub.matched() > 0 && jc_sub.matched() > 0 && cs_sub.matched() > 0 && gt_sub.matched() > 0;
    };
    const auto deadline = Clock::now() + std::chrono::seconds(10);
    while (Clock::now() < deadline && !all_matched()) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    if (!all_matched())
      std::cerr << "snake_launch: warning: the recorder did not discover every topic within 10 s" << std::endl;
    if (bag) {  // run.mcap from t = 0 too: the topics asked for, or the loop's when all are
      std::vector<std::string> essential = record_topics;
      if (essential.empty()) {
        for (const char* t : {"joint_states", "joint_commands", "controller_state", "ground_truth"})
          essential.push_back(ns + "/" + t);
        essential.insert(essential.end(), {"/clock", "/tf"});
      }
      if (!bag->wait_for(essential, std::max(1.0, std::chrono::duration<double>(deadline - Clock::now()).count())))
        std::cerr << "snake_launch: warning: run.mcap did not subscribe to every topic within 10 s" << std::endl;
    }
  });
  if (!up) {
    std::cerr << "snake_launch: " << nodes[failed].spec.name << " " << what << ":\n"
              << launch::NodeSupervisor::errors_of(nodes[failed]) << std::endl;
    return shutdown_all(1);
  }
  if (viewer_port > 0)
    std::cout << "snake_launch: live view: http://127.0.0.1:" << viewer_port << "/ (Foxglove or Lichtblick: "
              << "Foxglove WebSocket ws://127.0.0.1:" << viewer_port << ")" << std::endl;
  std::cout << "snake_launch: all active; running "
            << (spec.duration > 0 ? std::to_string(spec.duration) + " s of sim time" : std::string("until Ctrl-C"))
            << std::endl;

  const auto wall_start = Clock::now();
  double last_print = 0.0;
  std::map<std::size_t, Clock::time_point> respawn_due;     // node index -> when to start it again
  std::map<std::size_t, Clock::time_point> reactivate_due;  // node index -> when to drive it back to active
  auto after_respawn_delay = [](const launch::RunningNode& n) {
    return Clock::now() +
           std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(n.spec.respawn_delay));
  };
  while (!g_stop) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));  // the status line's pace
    const auto progress = recorder.progress();
    const double wall = std::chrono::duration<double>(Clock::now() - wall_start).count();
    if (wall - last_print >= 1.0) {
      last_print = wall;
      std::printf("\r  t %7.2f s | RTF %5.2f | displacement %6.3f m | modes%s        ", progress.sim_time_s,
                  progress.sim_time_s / wall, progress.displacement_m, progress.modes.c_str());
      std::fflush(stdout);
    }
    if (spec.duration > 0 && progress.sim_time_s >= spec.duration) break;
    if (const auto* gone = supervisor->exited()) {
      std::cerr << "\nsnake_launch: " << gone->spec.name << " exited unexpectedly:\n"
                << launch::NodeSupervisor::errors_of(*gone) << std::endl;
      if (!gone->spec.respawn) return shutdown_all(1);
      const auto index = static_cast<std::size_t>(gone - nodes.data());
      respawn_due[index] = after_respawn_delay(*gone);
    }
    // A node that raised an error (the HAL when its modules go quiet) ends unconfigured; with
    // respawn it is driven back through configure and activate, else the run ends.
    while (const auto fault = monitor.next_fault()) {
      launch::RunningNode& n = nodes[*fault];
      ++n.faults;
      std::cerr << "\nsnake_launch: " << n.spec.name << " faulted (error processing):\n"
                << launch::NodeSupervisor::errors_of(n) << std::endl;
      if (!n.spec.respawn) return shutdown_all(1);
      reactivate_due[*fault] = after_respawn_delay(n);
    }
    for (auto it = reactivate_due.begin(); it != reactivate_due.end();) {
      if (Clock::now() < it->second) {
        ++it;
        continue;
      }
      launch::RunningNode& n = nodes[it->first];
      driver.transition(it->first, Transition::kConfigure);  // fails if it stayed inactive: activate then
      if (!driver.transition(it->first, Transition::kActivate)) {
        std::cerr << "\nsnake_launch: " << n.spec.name << " did not come back; again in " << n.spec.respawn_delay
                  << " s" << std::endl;
        it->second = after_respawn_delay(n);
        ++it;
        continue;
      }
      ++n.reactivations;
      std::cout << "\nsnake_launch: re-activated " << n.spec.name << " (" << n.reactivations << ")" << std::endl;
      it = reactivate_due.erase(it);
    }
    for (auto it = respawn_due.begin(); it != respawn_due.end();) {
      if (Clock::now() < it->second) {
        ++it;
        continue;
      }
      if (!supervisor->respawn(it->first)) {
        std::cerr << "snake_launch: cannot respawn " << nodes[it->first].spec.name << std::endl;
        return shutdown_all(1);
      }
      std::cout << "\nsnake_launch: respawned " << nodes[it->first].spec.name << " (" << nodes[it->first].respawns
                << "), autostart" << std::endl;
      it = respawn_due.erase(it);
    }
  }
  const double wall_total = std::chrono::duration<double>(Clock::now() - wall_start).count();
  std::cout << "\nsnake_launch: " << (g_stop ? "interrupted" : "done") << ", deactivating" << std::endl;
  driver.deactivate_all();  // simulator first: physics stops
  int code = shutdown_all(0);

  // Summary.
  launch::RunSummary summary;
  recorder.finish(summary);
  if (bag) {
    bag->finish();
    const auto types = bag->types();
    for (const auto& [name, count] : bag->counts()) summary.files["run.mcap"][name] = {types.at(name), count};
    for (const auto& [name, why] : bag->unrecorded())
      std::cerr << "snake_launch: run.mcap: " << name << " not recorded: " << why << std::endl;
  }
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
  obstacles << "x,y,radius,sx,sy,yaw,z,sz\n";
  for (const auto& n : spec.nodes) {
    if (n.executable != "snake_sim") continue;
    try {
      const auto p =
          Parameters::load(sim::SimulatorComponent::declare(), n.params, node_fqn(spec.ns, n.name), n.overrides);
      auto world = sim::load_world_config(find_config_file(p.get_string("world_file")));
      if (p.get_int("seed") >= 0) world.seed = static_cast<std::uint64_t>(p.get_int("seed"));
      for (const auto& o : sim::place_obstacles(world))
        obstacles << o.x << "," << o.y << "," << o.radius << "," << o.sx << "," << o.sy << "," << o.yaw << "," << o.z
                  << "," << o.sz << "\n";
    } catch (const std::exception& e) {
      std::cerr << "snake_launch: obstacles for the plot: " << e.what() << std::endl;
    }
  }
  obstacles.close();  // the plot script reads it
  summary.name = spec.name;
  summary.strategy = control::to_string(cp.strategy);
  summary.wall_time_s = wall_total;
  summary.absition_frame = control::to_string(cp.absition_frame);
  summary.lateral_thresholds = {control::threshold_lower(cp.lateral), control::threshold_upper(cp.lateral)};
  summary.dorsal_thresholds = {control::threshold_lower(cp.dorsal), control::threshold_upper(cp.dorsal)};
  summary.interrupted = g_stop;
  for (const auto& n : nodes) summary.nodes.push_back({n.spec.name, n.faults, n.respawns, n.reactivations});
  // summary.json lists the folder's files (written again after the plots, which read it).
  auto write_summary = [&] {
    for (const auto& entry : fs::directory_iterator(run_dir))
      if (entry.is_regular_file() && !summary.files.count(entry.path().filename().string()))
        summary.files[entry.path().filename().string()] = {};
    summary.files["summary.json"] = {};
    try {
      launch::write_run_summary((run_dir / "summary.json").string(), summary);
    } catch (const std::exception& e) {
      std::cerr << "snake_launch: " << e.what() << std::endl;
      code = code == 0 ? 1 : code;
    }
  };
  write_summary();
  std::printf("snake_launch: displacement %.3f m in %.1f s of sim time (mean velocity %.4f m/s), RTF %.2f\n",
              summary.displacement_m(), summary.sim_time_s, summary.mean_velocity_m_s(), summary.real_time_factor());
  if (!no_video) {
    try {
      const auto started = Clock::now();
      const int frames = video::render_run_video(run_dir.string());
      std::printf("snake_launch: run.mp4: %d frames in %.1f s\n", frames,
                  std::chrono::duration<double>(Clock::now() - started).count());
    } catch (const std::exception& e) {
      std::cerr << "snake_launch: " << e.what() << std::endl;
    }
  }
  if (spec.plots) {
    const std::string script = find_config_file("../tools/plot_run.py");
    const std::string installed =
        (fs::path(executable_dir()) / ".." / "share" / "snake_dc" / "tools" / "plot_run.py").string();
    const std::string plot = fs::exists(installed) ? installed : script;
    if (!plot.empty() && fs::exists(plot)) {
      // No shell: the run folder's name goes to the script as one argument, whatever it holds.
      const std::string log = (run_dir / "logs" / "plot_run.log").string();
      const pid_t pid = spawn_process({"/usr/bin/python3", plot, run_dir.string()}, log);
      if (pid < 0 || wait_process(pid) != 0)
        std::cerr << "snake_launch: plotting failed (see " << log << ")" << std::endl;
    } else {
      std::cerr << "snake_launch: plot_run.py not found; skipping plots" << std::endl;
    }
    write_summary();
  }
  std::cout << "snake_launch: results in " << fs::absolute(run_dir).string() << "\n";
  for (const auto& f :
       {"summary.json", "run.mcap", "run.mp4", "absition.png", "regions.png", "amplitude.png", "path.png"})
    if (fs::exists(run_dir / f)) std::cout << "  " << (run_dir / f).string() << "\n";
  return code;
}
