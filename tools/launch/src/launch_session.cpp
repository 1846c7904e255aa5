#include "snake_dc/launch/launch_session.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <thread>

#include "sensor_msgs/msg/JointStatePubSubTypes.h"
#include "snake_dc/controller/controller_component.hpp"
#include "snake_dc/foxglove_bridge/foxglove_bridge_component.hpp"
#include "snake_dc/hal/hal_component.hpp"
#include "snake_dc/launch/bag_recorder.hpp"
#include "snake_dc/launch/controller_summary.hpp"
#include "snake_dc/launch/lifecycle_driver.hpp"
#include "snake_dc/launch/node_state_monitor.hpp"
#include "snake_dc/launch/node_supervisor.hpp"
#include "snake_dc/launch/run_recorder.hpp"
#include "snake_dc/launch/traverse_goal_sender.hpp"
#include "snake_dc/runtime/child_process.hpp"
#include "snake_dc/runtime/ros_names.hpp"
#include "snake_dc/runtime/run_folder.hpp"
#include "snake_dc/runtime/subscription.hpp"
#include "snake_dc/sim/simulator_component.hpp"
#include "snake_dc/video/run_video.hpp"
#include "snake_msgs/msg/BodyStatePubSubTypes.h"
#include "snake_msgs/msg/ControllerStatePubSubTypes.h"
#include "snake_msgs/msg/HalDiagnosticsPubSubTypes.h"
#include "snake_msgs/msg/JointCommandPubSubTypes.h"
#include "visualization_msgs/msg/MarkerArrayPubSubTypes.h"

namespace snake_dc::launch {

namespace fs = std::filesystem;
using namespace runtime;
using Clock = std::chrono::steady_clock;

namespace {

/// In-process nodes for --single-process.
std::unique_ptr<LifecycleNode> in_process_node(const NodeSpec& n, LifecycleNode::Options options) {
  if (n.executable == "snake_sim") return std::make_unique<sim::SimulatorComponent>(options);
  if (n.executable == "snake_hal") return std::make_unique<hal::HalComponent>(options);
  if (n.executable == "snake_controller") return std::make_unique<controller::ControllerComponent>(options);
  if (n.executable == "snake_foxglove_bridge") return std::make_unique<foxglove::FoxgloveBridgeComponent>(options);
  return nullptr;
}

/// How long the run's end waits to hear a node respawned just before it reach active.
constexpr auto kRespawnHeardTimeout = std::chrono::seconds(5);

Clock::time_point after_respawn_delay(const RunningNode& n) {
  return Clock::now() +
         std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(n.spec.respawn_delay));
}

/// run.mp4 drawn from run.mcap by the live page's 3D scene (tools/video/render_run_3d.mjs, in
/// headless Chromium); "" or why not. Prints the renderer's frame count and time.
std::string render_video_3d(const fs::path& run_dir) {
  const std::string script = find_tool_script("video/render_run_3d.mjs");
  if (script.empty()) return "video/render_run_3d.mjs not found";
  const std::string page = (fs::path(foxglove::page_dir()) / "render.html").string();
  const fs::path log = run_dir / "logs" / "run_video_3d.log";
  const pid_t pid = spawn_process({"/usr/bin/env", "node", script, run_dir.string(), page}, log.string());
  if (pid < 0 || wait_process(pid) != 0) return "render_run_3d.mjs failed (see " + log.string() + ")";
  std::ifstream in(log);
  std::string line, last;
  while (std::getline(in, line))
    if (line.rfind("frames ", 0) == 0) last = line;
  std::printf("snake_launch: run.mp4 (3D): %s\n", last.c_str());
  return {};
}

}  // namespace

/// What runs while the session does, in the order it is made; members go in the reverse order
/// (the subscriptions and monitor before the participant, the nodes last).
struct LaunchSession::Parts {
  std::unique_ptr<NodeSupervisor> supervisor;
  std::unique_ptr<DdsParticipant> participant;
  std::unique_ptr<LifecycleDriver> driver;
  std::unique_ptr<RunRecorder> recorder;
  std::unique_ptr<BagRecorder> bag;
  std::unique_ptr<NodeStateMonitor> monitor;
  std::unique_ptr<TraverseGoalSender> traverse;  // the launch's goal, once all are active
  std::unique_ptr<Subscription<sensor_msgs::msg::JointStatePubSubType>> joint_states;
  std::unique_ptr<Subscription<snake_msgs::msg::JointCommandPubSubType>> joint_commands;
  std::unique_ptr<Subscription<snake_msgs::msg::ControllerStatePubSubType>> controller_state;
  std::unique_ptr<Subscription<snake_msgs::msg::BodyStatePubSubType>> ground_truth;
  std::unique_ptr<Subscription<snake_msgs::msg::HalDiagnosticsPubSubType>> hal_diagnostics;
  std::unique_ptr<Subscription<visualization_msgs::msg::MarkerArrayPubSubType>> obstacles;

  bool recorder_matched(bool simulated) const {
    return joint_states->matched() > 0 && joint_commands->matched() > 0 && controller_state->matched() > 0 &&
           (!simulated || ground_truth->matched() > 0);
  }
};

LaunchSession::LaunchSession(const ResolvedLaunch& launch, const LaunchOptions& options)
    : spec_(launch.spec),
      ns_(normalize_namespace(spec_.ns)),
      simulated_(std::any_of(spec_.nodes.begin(), spec_.nodes.end(),
                             [](const auto& n) { return n.executable == "snake_sim"; })),
      options_(options),
      parts_(std::make_unique<Parts>()) {
  run_dir_ = stamped_folder(spec_.output_dir, spec_.name);
  fs::create_directories(run_dir_ / "params");
  fs::create_directories(run_dir_ / "logs");
  fs::copy_file(launch.file, run_dir_ / "params" / "launch.yaml");
  for (const auto& n : spec_.nodes)
    for (const auto& p : n.params)
      fs::copy_file(p, run_dir_ / "params" / (n.name + "_" + fs::path(p).filename().string()),
                    fs::copy_options::overwrite_existing);
  std::cout << "snake_launch: " << spec_.name << " -> " << run_dir_.string() << " ("
            << (spec_.single_process ? "single process" : "one process per component") << ")" << std::endl;

  // Start the components; the run recorder sees every topic from t = 0.
  Parts& p = *parts_;
  p.supervisor = std::make_unique<NodeSupervisor>(spec_, (run_dir_ / "logs").string(), in_process_node);
  p.participant = std::make_unique<DdsParticipant>(ns_ + "/snake_launch");
  p.driver = std::make_unique<LifecycleDriver>(*p.participant, spec_.ns, p.supervisor->nodes());
  p.recorder = std::make_unique<RunRecorder>(run_dir_.string(), spec_.duration);
  // The launch's own enclave under DDS Security: the recorder is part of snake_launch.
  if (!options_.no_bag)
    p.bag =
        std::make_unique<BagRecorder>((run_dir_ / "run.mcap").string(), options_.record_topics, ns_ + "/snake_launch");
  p.monitor = std::make_unique<NodeStateMonitor>(*p.participant, spec_.ns, p.supervisor->nodes(),
                                                 (run_dir_ / "transitions.csv").string());
  auto topic = [&](const char* name) { return topic_to_dds(ns_ + "/" + name); };
  RunRecorder& r = *p.recorder;
  p.joint_states = std::make_unique<Subscription<sensor_msgs::msg::JointStatePubSubType>>(
      *p.participant, topic("joint_states"), QosProfile::sensor_data(),
      [&r](const auto& m, const auto&) { r.on_joint_states(m); });
  p.joint_commands = std::make_unique<Subscription<snake_msgs::msg::JointCommandPubSubType>>(
      *p.participant, topic("joint_commands"), QosProfile::sensor_data(),
      [&r](const auto& m, const auto&) { r.on_joint_commands(m); });
  p.controller_state = std::make_unique<Subscription<snake_msgs::msg::ControllerStatePubSubType>>(
      *p.participant, topic("controller_state"), QosProfile::sensor_data(),
      [&r](const auto& m, const auto&) { r.on_controller_state(m); });
  p.ground_truth = std::make_unique<Subscription<snake_msgs::msg::BodyStatePubSubType>>(
      *p.participant, topic("ground_truth"), QosProfile::sensor_data(),
      [&r](const auto& m, const auto&) { r.on_ground_truth(m); });
  p.hal_diagnostics = std::make_unique<Subscription<snake_msgs::msg::HalDiagnosticsPubSubType>>(
      *p.participant, topic("hal_diagnostics"), QosProfile::sensor_data(),
      [&r](const auto& m, const auto&) { r.on_hal_diagnostics(m); });
  p.obstacles = std::make_unique<Subscription<visualization_msgs::msg::MarkerArrayPubSubType>>(
      *p.participant, topic("obstacles"), QosProfile::latched(),
      [&r](const auto& m, const auto&) { r.on_obstacles(m); });
}

LaunchSession::~LaunchSession() = default;  // Parts goes in reverse: subscriptions first, nodes last

void LaunchSession::kill_all_now() const { parts_->supervisor->kill_all_now(); }

int LaunchSession::run(const std::atomic<bool>& stop) {
  Parts& p = *parts_;
  p.driver->give_up_when(&stop);  // Ctrl-C ends a transition in progress too
  auto& nodes = p.supervisor->nodes();
  std::size_t failed = 0;
  std::string what;
  const bool up = p.driver->bring_up(failed, what, [&] {
    // The recording must see the run from t = 0: wait until it has matched every publisher.
    const auto deadline = Clock::now() + std::chrono::seconds(10);
    while (Clock::now() < deadline && !stop && !p.recorder_matched(simulated_))
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    if (!p.recorder_matched(simulated_))
      std::cerr << "snake_launch: warning: the recorder did not discover every topic within 10 s" << std::endl;
    if (p.bag) {  // run.mcap from t = 0 too: the topics asked for, or the loop's when all are
      std::vector<std::string> essential = options_.record_topics;
      if (essential.empty()) {
        for (const char* t : {"joint_states", "joint_commands", "controller_state"}) essential.push_back(ns_ + "/" + t);
        if (simulated_) essential.insert(essential.end(), {ns_ + "/ground_truth", "/clock", "/tf"});
      }
      if (!p.bag->wait_for(essential, std::max(1.0, std::chrono::duration<double>(deadline - Clock::now()).count())))
        std::cerr << "snake_launch: warning: run.mcap did not subscribe to every topic within 10 s" << std::endl;
    }
  });
  if (!up) {
    if (stop) {
      std::cerr << "snake_launch: interrupted during bring-up (" << nodes[failed].spec.name << ": " << what
                << "); stopping every node (" << nodes[failed].spec.name << ", mid-transition: SIGKILL)" << std::endl;
      p.supervisor->kill_node(failed);
      p.supervisor->stop_all();
      return 130;  // as a shell reports SIGINT
    }
    std::cerr << "snake_launch: " << nodes[failed].spec.name << " " << what << ":\n"
              << NodeSupervisor::errors_of(nodes[failed]) << std::endl;
    p.supervisor->stop_all();
    return 1;
  }
  if (options_.viewer_port > 0)
    std::cout << "snake_launch: live view: http://127.0.0.1:" << options_.viewer_port
              << "/ (Foxglove or Lichtblick: Foxglove WebSocket ws://127.0.0.1:" << options_.viewer_port << ")"
              << std::endl;
  for (const auto& n : spec_.nodes)
    if (n.executable == "snake_controller")  // how to drive what runs (issue 45)
      std::cout << "snake_launch: drive it with the live page's pad, snakectl teleop, or any geometry_msgs/Twist on "
                << ns_ << "/cmd_vel (clamped to " << n.name << "'s teleop.max_linear and teleop.max_angular: "
                << "snakectl param get " << ns_ << "/" << n.name << " teleop.max_linear); send it to a point with "
                << "geometry_msgs/PoseStamped on " << ns_ << "/goal_pose (frame odom) or the " << ns_
                << "/traverse action" << std::endl;
  std::cout << "snake_launch: all active; running "
            << (spec_.duration > 0 ? std::to_string(spec_.duration) + (simulated_ ? " s of sim time" : " s")
                                   : std::string("until Ctrl-C"))
            << std::endl;
  if (spec_.traverse)
    p.traverse = std::make_unique<TraverseGoalSender>(*p.participant, ns_ + "/traverse", *spec_.traverse,
                                                      (run_dir_ / "traverse.csv").string());
  const auto wall_start = Clock::now();
  const int lost = supervise(stop, wall_start);
  if (lost != 0) {
    p.supervisor->stop_all();
    return lost;
  }
  const double wall_total = std::chrono::duration<double>(Clock::now() - wall_start).count();
  // A node respawned just before the end may not have been matched yet: its configure and activate
  // reach transitions.csv as its writer's history once it is (bounded: a second Ctrl-C still kills).
  const auto heard_deadline = Clock::now() + kRespawnHeardTimeout;
  while (!unheard_respawns_.empty() && Clock::now() < heard_deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    announce_heard_respawns();
  }
  for (const auto& [index, events] : unheard_respawns_)
    std::cerr << "\nsnake_launch: warning: the respawned " << nodes[index].spec.name
              << " was not heard reaching active: transitions.csv may lack its transitions" << std::endl;
  std::cout << "\nsnake_launch: " << (stop ? "interrupted" : "done") << ", deactivating" << std::endl;
  p.driver->give_up_when(nullptr);  // the orderly end is not interrupted by the Ctrl-C that asked for it
  p.driver->deactivate_all();       // simulator first: physics stops
  p.supervisor->stop_all();
  return write_artifacts(0, stop, wall_total);
}

int LaunchSession::supervise(const std::atomic<bool>& stop, Clock::time_point wall_start) {
  Parts& p = *parts_;
  auto& nodes = p.supervisor->nodes();
  double last_print = 0.0;
  std::map<std::size_t, Clock::time_point> respawn_due;     // node index -> when to start it again
  std::map<std::size_t, Clock::time_point> reactivate_due;  // node index -> when to drive it back to active
  while (!stop) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));  // the status line's pace
    const auto progress = p.recorder->progress();
    const double wall = std::chrono::duration<double>(Clock::now() - wall_start).count();
    if (wall - last_print >= 1.0) {
      last_print = wall;
      if (simulated_)
        std::printf("\r  t %7.2f s | RTF %5.2f | displacement %6.3f m | modes%s        ", progress.sim_time_s,
                    progress.sim_time_s / wall, progress.displacement_m, progress.modes.c_str());
      else
        std::printf("\r  t %7.2f s | modes%s        ", wall, progress.modes.c_str());
      std::fflush(stdout);
    }
    if (spec_.duration > 0 && (simulated_ ? progress.sim_time_s : wall) >= spec_.duration) break;
    if (const auto* gone = p.supervisor->exited()) {
      std::cerr << "\nsnake_launch: " << gone->spec.name
                << " died while running: " << runtime::describe_wait_status(gone->exit_status) << " (log: " << gone->log
                << "):\n"
                << NodeSupervisor::errors_of(*gone) << std::endl;
      if (!gone->spec.respawn) return 1;
      respawn_due[static_cast<std::size_t>(gone - nodes.data())] = after_respawn_delay(*gone);
    }
    // A node that raised an error (the HAL when its modules go quiet) ends unconfigured; with
    // respawn it is driven back through configure and activate, else the run ends.
    while (const auto fault = p.monitor->next_fault()) {
      RunningNode& n = nodes[*fault];
      ++n.faults;
      std::cerr << "\nsnake_launch: " << n.spec.name << " faulted (error processing):\n"
                << NodeSupervisor::errors_of(n) << std::endl;
      if (!n.spec.respawn) return 1;
      reactivate_due[*fault] = after_respawn_delay(n);
    }
    for (auto it = reactivate_due.begin(); it != reactivate_due.end();) {
      if (Clock::now() < it->second) {
        ++it;
        continue;
      }
      RunningNode& n = nodes[it->first];
      p.driver->transition(it->first, Transition::kConfigure);  // fails if it stayed inactive: activate then
      if (!p.driver->transition(it->first, Transition::kActivate)) {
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
      if (!p.supervisor->respawn(it->first)) {
        std::cerr << "snake_launch: cannot respawn " << nodes[it->first].spec.name << std::endl;
        return 1;
      }
      std::cout << "\nsnake_launch: respawned " << nodes[it->first].spec.name << " (" << nodes[it->first].respawns
                << "), autostart" << std::endl;
      unheard_respawns_[it->first] = p.monitor->events_from(it->first);
      it = respawn_due.erase(it);
    }
    announce_heard_respawns();
  }
  return 0;
}

void LaunchSession::announce_heard_respawns() {
  Parts& p = *parts_;
  for (auto it = unheard_respawns_.begin(); it != unheard_respawns_.end();) {
    if (!p.monitor->active_after(it->first, it->second)) {
      ++it;
      continue;
    }
    const RunningNode& n = p.supervisor->nodes()[it->first];
    std::cout << "\nsnake_launch: " << n.spec.name << " active again (respawn " << n.respawns << ")" << std::endl;
    it = unheard_respawns_.erase(it);
  }
}

int LaunchSession::write_artifacts(int code, bool interrupted, double wall_s) {
  Parts& p = *parts_;
  RunSummary summary;
  p.recorder->finish(summary);
  if (p.bag) {
    p.bag->finish();
    const auto types = p.bag->types();
    for (const auto& [name, count] : p.bag->counts()) summary.files["run.mcap"][name] = {types.at(name), count};
    for (const auto& [name, why] : p.bag->unrecorded())
      std::cerr << "snake_launch: run.mcap: " << name << " not recorded: " << why << std::endl;
  }
  summarize_controller(spec_, summary);
  if (p.traverse) summary.traverse = p.traverse->record();
  summary.name = spec_.name;
  summary.wall_time_s = wall_s;
  summary.interrupted = interrupted;
  for (const auto& n : p.supervisor->nodes())
    summary.nodes.push_back({n.spec.name, n.faults, n.respawns, n.reactivations});
  // summary.json lists the folder's files (written again after the plots, which read it).
  auto write_summary = [&] {
    for (const auto& entry : fs::directory_iterator(run_dir_))
      if (entry.is_regular_file() && !summary.files.count(entry.path().filename().string()))
        summary.files[entry.path().filename().string()] = {};
    summary.files["summary.json"] = {};
    try {
      write_run_summary((run_dir_ / "summary.json").string(), summary);
    } catch (const std::exception& e) {
      std::cerr << "snake_launch: " << e.what() << std::endl;
      code = code == 0 ? 1 : code;
    }
  };
  write_summary();
  if (simulated_)
    std::printf("snake_launch: displacement %.3f m in %.1f s of sim time (mean velocity %.4f m/s), RTF %.2f\n",
                summary.displacement_m(), summary.sim_time_s, summary.mean_velocity_m_s(), summary.real_time_factor());
  else
    std::printf("snake_launch: %.1f s; no simulator, so no ground truth (displacement) and no run.mp4\n", wall_s);
  if (!options_.no_video && simulated_ && options_.video_3d) {
    const std::string error = render_video_3d(run_dir_);
    if (!error.empty()) std::cerr << "snake_launch: " << error << "; no run.mp4" << std::endl;
  } else if (!options_.no_video && simulated_) {
    try {
      const auto started = Clock::now();
      const int frames = video::render_run_video(run_dir_.string());
      std::printf("snake_launch: run.mp4: %d frames in %.1f s\n", frames,
                  std::chrono::duration<double>(Clock::now() - started).count());
    } catch (const std::exception& e) {
      std::cerr << "snake_launch: " << e.what() << std::endl;
    }
  }
  if (spec_.plots) {
    const std::string error = run_plot_script("plot_run.py", run_dir_, run_dir_ / "logs" / "plot_run.log");
    if (!error.empty()) std::cerr << "snake_launch: " << error << "; no plots" << std::endl;
    write_summary();
  }
  std::cout << "snake_launch: results in " << fs::absolute(run_dir_).string() << "\n";
  for (const auto& f :
       {"summary.json", "run.mcap", "run.mp4", "absition.png", "regions.png", "amplitude.png", "path.png"})
    if (fs::exists(run_dir_ / f)) std::cout << "  " << (run_dir_ / f).string() << "\n";
  return code;
}

}  // namespace snake_dc::launch
