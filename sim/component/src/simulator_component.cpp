#include "snake_dc/sim/simulator_component.hpp"

#include "snake_dc/sim/scene_messages.hpp"
#include "snake_dc/sim/simulator_settings.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "rosgraph_msgs/msg/ClockPubSubTypes.h"
#include "snake_dc/modules/module_messages.hpp"
#include "snake_dc/runtime/config_files.hpp"
#include "snake_dc/runtime/publisher.hpp"
#include "snake_dc/runtime/ros_names.hpp"
#include "snake_dc/runtime/service.hpp"
#include "snake_dc/runtime/steady_clock.hpp"
#include "snake_dc/runtime/subscription.hpp"
#include "snake_dc/runtime/time_conversions.hpp"
#include "snake_msgs/msg/BodyStatePubSubTypes.h"
#include "snake_msgs/msg/ModuleCommandArrayPubSubTypes.h"
#include "snake_msgs/msg/ModuleFeedbackArrayPubSubTypes.h"
#include "snake_msgs/srv/ResetSimulationPubSubTypes.h"
#include "std_msgs/msg/StringPubSubTypes.h"
#include "tf2_msgs/msg/TFMessagePubSubTypes.h"
#include "visualization_msgs/msg/MarkerArrayPubSubTypes.h"

namespace snake_dc::sim {

using namespace snake_dc::runtime;

struct SimulatorComponent::Endpoints {
  explicit Endpoints(SimulatorComponent& c)
      : feedback(c.participant(), topic_to_dds(c.resolve("module_feedback")), QosProfile::sensor_data()),
        ground_truth(c.participant(), topic_to_dds(c.resolve("ground_truth")), QosProfile::sensor_data()),
        clock(c.participant(), topic_to_dds("/clock"), QosProfile::sensor_data()),
        tf(c.participant(), topic_to_dds("/tf"), QosProfile{true, false, 100}),
        robot_description(c.participant(), topic_to_dds(c.resolve("robot_description")), QosProfile::latched()),
        obstacles(c.participant(), topic_to_dds(c.resolve("obstacles")), QosProfile::latched()) {}
  Publisher<snake_msgs::msg::ModuleFeedbackArrayPubSubType> feedback;
  Publisher<snake_msgs::msg::BodyStatePubSubType> ground_truth;
  Publisher<rosgraph_msgs::msg::ClockPubSubType> clock;
  Publisher<tf2_msgs::msg::TFMessagePubSubType> tf;  // world -> link_00.. from ground truth
  Publisher<std_msgs::msg::StringPubSubType> robot_description;
  Publisher<visualization_msgs::msg::MarkerArrayPubSubType> obstacles;
  std::unique_ptr<Subscription<snake_msgs::msg::ModuleCommandArrayPubSubType>> commands;
  std::unique_ptr<ServiceServer<snake_msgs::srv::ResetSimulation_RequestPubSubType,
                                snake_msgs::srv::ResetSimulation_ResponsePubSubType>>
      reset;
  modules::FeedbackFrame frame;
  snake_msgs::msg::ModuleFeedbackArray feedback_msg;
};

SimulatorComponent::SimulatorComponent(Options options)
    : LifecycleNode(std::move(options), declare_simulator_parameters()) {
  serve();
}
SimulatorComponent::~SimulatorComponent() { stop(); }

void SimulatorComponent::report_diagnostics(DiagnosticReport& report) const {
  report.add("sim_time", std::to_string(sim_time()));
  report.add("rejected_commands", rejected_commands());
}

CallbackReturn SimulatorComponent::on_configure(const Parameters& p) {
  try {
    SimulatorSetup setup = simulator_setup_from(p);
    auto simulator = std::make_unique<SnakeSimulator>(setup.world, setup.params);
    // Under sim_mutex_: /diagnostics reads simulator_ on its own thread (found by ThreadSanitizer).
    std::lock_guard<std::mutex> lock(sim_mutex_);
    setup_ = std::move(setup);
    simulator_ = std::move(simulator);
    module_count_ = static_cast<std::size_t>(simulator_->module_count());
    rejected_on_arrival_ = 0;
  } catch (const std::exception& e) {
    set_error(e.what());
    return CallbackReturn::kFailure;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    latency_.restart(setup_.settings.latency_warmup);
  }
  next_ground_truth_ = 0.0;
  endpoints_ = std::make_unique<Endpoints>(*this);
  endpoints_->commands = std::make_unique<Subscription<snake_msgs::msg::ModuleCommandArrayPubSubType>>(
      participant(), topic_to_dds(resolve("module_commands")), QosProfile::sensor_data(),
      [this](const snake_msgs::msg::ModuleCommandArray& m, const auto&) {
        std::lock_guard<std::mutex> lock(mutex_);
        // Checked on arrival, as a module checks what reaches it: an invalid entry is counted and
        // dropped (that module keeps its last valid command), whether or not this array is the one
        // applied (realtime applies the newest; lockstep only the answer to its feedback).
        pending_.clear();
        for (const auto& entry : m.modules()) {
          const modules::RawCommand c = modules::from_message(entry);
          if (valid_module_command(c, module_count_))
            pending_.push_back(c);
          else
            ++rejected_on_arrival_;
        }
        pending_sequence_ = m.feedback_sequence_number();
        have_pending_ = true;
        if (running_) latency_.answered(pending_sequence_, steady_seconds(), sim_time_.load());
        cv_.notify_all();
      });
  endpoints_->reset = std::make_unique<ServiceServer<snake_msgs::srv::ResetSimulation_RequestPubSubType,
                                                     snake_msgs::srv::ResetSimulation_ResponsePubSubType>>(
      participant(), resolve("~/reset"),
      [this](const snake_msgs::srv::ResetSimulation_Request& r, const RequestId& id) {
        // Building a world takes a while: not on the DDS listener thread, but on the component's
        // own reset worker, joined by release() before the endpoints and the world go.
        std::lock_guard<std::mutex> lock(reset_mutex_);
        if (!accepting_resets_ || resetting_) {
          snake_msgs::srv::ResetSimulation_Response busy;
          busy.success(false);
          busy.message(accepting_resets_ ? "a reset is already in progress" : "shutting down");
          endpoints_->reset->reply(id, busy);
          return;
        }
        if (reset_worker_.joinable()) reset_worker_.join();  // the previous one has finished
        resetting_ = true;
        reset_worker_ = std::thread([this, r, id] {
          snake_msgs::srv::ResetSimulation_Response reply;
          const std::string error = reset(r.seed(), r.random_start(), r.pose_jitter(), r.noise_seed());
          reply.success(error.empty());
          reply.message(error.empty() ? start_text() : error);
          endpoints_->reset->reply(id, reply);
          resetting_ = false;
        });
      });
  {
    std::lock_guard<std::mutex> lock(reset_mutex_);
    accepting_resets_ = true;
  }
  log_info("world '" + simulator_->world().name + "' (" + setup_.world_file +
           "): " + std::to_string(simulator_->obstacles().size()) + " obstacles, " + start_text() + ", " +
           (setup_.lockstep ? "lockstep" : "realtime"));
  publish_scene();
  looping_ = true;
  thread_ = std::thread([this] { loop(); });
  return CallbackReturn::kSuccess;
}

std::string SimulatorComponent::reset(std::int64_t seed, bool random_start, double pose_jitter,
                                      std::int64_t noise_seed) {
  WorldConfig world = setup_.world;
  if (seed >= 0) world.seed = static_cast<std::uint64_t>(seed);
  world.start.random = random_start || setup_.world.start.random;
  SimParams params = setup_.params;
  params.pose_jitter = pose_jitter;
  params.noise_seed = noise_seed > 0 ? static_cast<std::uint64_t>(noise_seed) : 0;
  std::unique_ptr<SnakeSimulator> fresh;
  try {
    fresh = std::make_unique<SnakeSimulator>(world, params);
  } catch (const std::exception& e) {
    return e.what();  // the old world keeps running
  }
  std::lock_guard<std::mutex> lock(sim_mutex_);
  simulator_ = std::move(fresh);
  next_ground_truth_ = 0.0;
  sim_time_ = 0.0;
  {
    std::lock_guard<std::mutex> pending(mutex_);
    have_pending_ = false;
  }
  publish_scene();  // a new seed: new obstacles
  log_info("reset: seed " + std::to_string(world.seed) + ", " + start_text());
  return "";
}

void SimulatorComponent::publish_feedback() {
  Endpoints& e = *endpoints_;
  simulator_->sample_feedback(e.frame);
  auto& m = e.feedback_msg;
  m.header().stamp(from_ns(e.frame.stamp_ns));
  m.sequence_number(e.frame.sequence);
  m.modules().resize(e.frame.modules.size());
  for (std::size_t i = 0; i < e.frame.modules.size(); ++i) {
    modules::to_message(e.frame.modules[i], m.modules()[i]);
    m.modules()[i].rejected_commands(
        static_cast<std::uint32_t>(simulator_->rejected_commands() + rejected_on_arrival_.load()));
  }
  rosgraph_msgs::msg::Clock clock;
  clock.clock(from_ns(e.frame.stamp_ns));
  e.clock.publish(clock);
  sim_time_ = simulator_->time();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    latency_.published(e.frame.sequence, steady_seconds(), sim_time_.load(), running_ && !setup_.lockstep,
                       static_cast<std::uint64_t>(setup_.steps_per_period));
  }
  e.feedback.publish(m);
}

void SimulatorComponent::publish_ground_truth() {
  const auto msg = body_state_message(simulator_->body(), simulator_->time());
  endpoints_->ground_truth.publish(msg);
  endpoints_->tf.publish(link_transforms(msg));
}

void SimulatorComponent::publish_scene() {
  std::ifstream urdf(setup_.params.robot_urdf);
  std::stringstream text;
  text << urdf.rdbuf();
  std_msgs::msg::String description;
  description.data(text.str());
  endpoints_->robot_description.publish(description);
  endpoints_->obstacles.publish(obstacle_markers(simulator_->obstacles(), setup_.world));
}

void SimulatorComponent::loop() {
  using Clock = std::chrono::steady_clock;
  auto next_wall = Clock::now();
  while (looping_) {
    std::unique_lock<std::mutex> sim_lock(sim_mutex_);
    if (!running_) {
      publish_feedback();
      sim_lock.unlock();
      std::unique_lock<std::mutex> lock(mutex_);
      cv_.wait_for(lock, std::chrono::duration<double>(setup_.idle_feedback_period),
                   [&] { return running_ || !looping_; });
      next_wall = Clock::now();
      continue;
    }
    if (simulator_->time() + 1e-12 >= next_ground_truth_) {
      publish_ground_truth();
      next_ground_truth_ += setup_.settings.ground_truth_period;
    }
    const SnakeSimulator* world = simulator_.get();
    const std::uint64_t sequence = simulator_->steps();
    publish_feedback();
    std::vector<modules::RawCommand> commands;
    if (setup_.lockstep) {
      // Wait for the answer to this feedback without holding the world (a reset may come), and
      // re-send it when it got lost (best effort).
      sim_lock.unlock();
      std::unique_lock<std::mutex> lock(mutex_);
      while (looping_ && running_ && !(have_pending_ && pending_sequence_ == sequence)) {
        if (!cv_.wait_for(lock, std::chrono::milliseconds(50),
                          [&] { return (have_pending_ && pending_sequence_ == sequence) || !running_ || !looping_; })) {
          lock.unlock();
          {
            std::lock_guard<std::mutex> resend(sim_mutex_);
            if (simulator_.get() == world) publish_feedback();
          }
          lock.lock();
        }
      }
      if (!running_ || !looping_) continue;
      commands = pending_;
      have_pending_ = false;
      lock.unlock();
      sim_lock.lock();
      if (simulator_.get() != world) continue;  // reset while waiting: start over
    } else {
      std::lock_guard<std::mutex> lock(mutex_);
      if (have_pending_) commands = pending_;
      have_pending_ = false;
    }
    if (!commands.empty()) simulator_->apply_commands(commands);
    for (int k = 0; k < setup_.steps_per_period; ++k) simulator_->step();
    sim_lock.unlock();
    if (!setup_.lockstep) {
      next_wall +=
          std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(setup_.settings.control_period));
      std::this_thread::sleep_until(next_wall);
    }
  }
}

CallbackReturn SimulatorComponent::on_activate() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    running_ = true;
    have_pending_ = false;
  }
  cv_.notify_all();
  return CallbackReturn::kSuccess;
}

SimulatorComponent::LatencyStats SimulatorComponent::latency() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return latency_.stats();
}

std::uint64_t SimulatorComponent::rejected_commands() const {
  std::lock_guard<std::mutex> lock(sim_mutex_);
  return (simulator_ ? simulator_->rejected_commands() : 0) + rejected_on_arrival_.load();
}

std::vector<double> SimulatorComponent::joint_positions() const {
  std::lock_guard<std::mutex> lock(sim_mutex_);
  return simulator_ ? simulator_->joint_positions() : std::vector<double>{};
}

std::string SimulatorComponent::start_text() const {
  const StartPose& start = simulator_->start();
  return "start (" + std::to_string(start.x) + ", " + std::to_string(start.y) + ", heading " +
         std::to_string(start.heading) + ")";
}

CallbackReturn SimulatorComponent::on_deactivate() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    running_ = false;
  }
  cv_.notify_all();
  const LatencyStats s = latency();
  char text[256];
  std::snprintf(text, sizeof(text),
                "loop latency over %zu cycles: median %.1f us, p99 %.1f us, max %.1f us, missed %zu (%s)", s.cycles,
                s.median_us, s.p99_us, s.max_us, s.missed, setup_.lockstep ? "lockstep" : "realtime");
  log_info(text);
  if (!setup_.settings.latency_report.empty()) std::ofstream(setup_.settings.latency_report) << text << "\n";
  return CallbackReturn::kSuccess;
}

void SimulatorComponent::release() {
  {
    std::lock_guard<std::mutex> lock(reset_mutex_);
    accepting_resets_ = false;  // no new worker after this
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    looping_ = false;
    running_ = false;
  }
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();
  if (reset_worker_.joinable()) reset_worker_.join();
  endpoints_.reset();
  std::lock_guard<std::mutex> lock(sim_mutex_);  // /diagnostics may be reading it
  simulator_.reset();
}

}  // namespace snake_dc::sim
