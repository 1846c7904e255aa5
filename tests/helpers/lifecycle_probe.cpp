// Test component: a LifecycleNode whose callbacks do what its parameters say.
//   configure_result, activate_result: success | failure | error | throw | crash (SIGSEGV)
//   configure_delay, deactivate_delay: seconds on_configure / on_deactivate take;  gain: bounded value [0, 10]
// While active it publishes sensor_msgs/JointState on ~/heartbeat at 50 Hz.
#include <atomic>
#include <chrono>
#include <csignal>
#include <stdexcept>
#include <thread>

#include "lifecycle_probe.hpp"

namespace snake_dc::test {

using namespace snake_dc::runtime;

ParameterDeclarations LifecycleProbe::declare() {
  ParameterDeclarations d;
  const std::vector<std::string> results = {"success", "failure", "error", "throw", "crash"};
  d.add_string("configure_result", "success", "what on_configure returns").one_of(results);
  d.add_string("activate_result", "success", "what on_activate returns").one_of(results);
  d.add_double("configure_delay", 0.0, "time on_configure takes, s").range(0.0, 60.0);
  d.add_double("deactivate_delay", 0.0, "time on_deactivate takes, s").range(0.0, 60.0);
  d.add_double("gain", 1.0, "a bounded test value").range(0.0, 10.0);
  return d;
}

LifecycleProbe::LifecycleProbe(Options options) : LifecycleNode(std::move(options), declare()) { serve(); }
LifecycleProbe::~LifecycleProbe() { stop(); }

CallbackReturn LifecycleProbe::result(const std::string& what) {
  if (what == "failure") return CallbackReturn::kFailure;
  if (what == "error") return CallbackReturn::kError;
  if (what == "throw") throw std::runtime_error("probe callback threw");
  if (what == "crash") std::raise(SIGSEGV);  // what a null dereference would do
  return CallbackReturn::kSuccess;
}

CallbackReturn LifecycleProbe::on_configure(const Parameters& p) {
  std::this_thread::sleep_for(std::chrono::duration<double>(p.get_double("configure_delay")));
  activate_result_ = p.get_string("activate_result");
  deactivate_delay_ = p.get_double("deactivate_delay");
  heartbeat_ = std::make_unique<Publisher<sensor_msgs::msg::JointStatePubSubType>>(
      participant(), topic_to_dds(resolve("~/heartbeat")), QosProfile::sensor_data());
  configured_count++;
  return result(p.get_string("configure_result"));
}

CallbackReturn LifecycleProbe::on_activate() {
  const auto r = result(activate_result_);
  if (r != CallbackReturn::kSuccess) return r;
  beating_ = true;
  beat_thread_ = std::thread([this] {
    sensor_msgs::msg::JointState js;
    js.name({"probe"});
    js.position({0.0});
    while (beating_) {
      js.position()[0] += 1.0;
      heartbeat_->publish(js);
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  });
  return CallbackReturn::kSuccess;
}

CallbackReturn LifecycleProbe::on_deactivate() {
  std::this_thread::sleep_for(std::chrono::duration<double>(deactivate_delay_));
  beating_ = false;
  if (beat_thread_.joinable()) beat_thread_.join();
  return CallbackReturn::kSuccess;
}

CallbackReturn LifecycleProbe::on_cleanup() {
  heartbeat_.reset();
  return CallbackReturn::kSuccess;
}

CallbackReturn LifecycleProbe::on_shutdown(State) {
  on_deactivate();
  heartbeat_.reset();
  return CallbackReturn::kSuccess;
}

}  // namespace snake_dc::test
