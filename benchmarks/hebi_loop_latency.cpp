// Loop latency through HEBI's imitation group: HEBI feedback (its thread) -> HAL -> joint_states ->
// controller -> joint_commands -> HAL -> HEBI command, at 200 Hz and 1 kHz, the HAL and the
// controller composed in one process or as two processes (the controller a snake_controller child).
// Latency: from a feedback frame's arrival in the HAL's bus to the HAL's write of the position
// command answering it. Missed: frames whose answer came after the next frame, or never.
//   hebi_loop_latency [composed|processes] [seconds per rate]   (built with the HEBI bus only)
#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <mutex>
#include <thread>

#include <sys/wait.h>

#include "snake_dc/controller/controller_component.hpp"
#include "snake_dc/hal/hal_component.hpp"
#include "snake_dc/hal/hebi_module_bus.hpp"
#include "snake_dc/runtime/child_process.hpp"
#include "snake_dc/runtime/config_files.hpp"

using namespace snake_dc;
using namespace snake_dc::runtime;
using Clock = std::chrono::steady_clock;

namespace {

/// The HEBI bus with each frame's arrival and each answer's write timed (no allocation per frame).
class TimingBus : public hal::ModuleBus {
 public:
  TimingBus(std::unique_ptr<hal::HebiModuleBus> bus, std::size_t capacity)
      : bus_(std::move(bus)), arrived_(capacity), answered_(capacity) {}
  bool open(FeedbackHandler handler, std::string& error) override {
    return bus_->open(
        [this, handler = std::move(handler)](const modules::FeedbackFrame& f) {
          if (f.sequence < arrived_.size()) arrived_[f.sequence] = now_ns();
          handler(f);
        },
        error);
  }
  void close() override { bus_->close(); }
  bool write(const modules::CommandFrame& frame) override {
    const auto seq = frame.feedback_sequence;
    if (!frame.modules.empty() && frame.modules[0].mode == modules::ModuleMode::kPosition && seq < answered_.size() &&
        answered_[seq] == 0)
      answered_[seq] = now_ns();
    return bus_->write(frame);
  }
  const std::vector<std::int64_t>& arrived() const { return arrived_; }
  const std::vector<std::int64_t>& answered() const { return answered_; }

 private:
  static std::int64_t now_ns() {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now().time_since_epoch()).count();
  }
  std::unique_ptr<hal::HebiModuleBus> bus_;
  std::vector<std::int64_t> arrived_, answered_;  // by feedback sequence (the bus counts from 1)
};

void report(const char* mode, double rate, const TimingBus& bus, std::uint64_t first, std::uint64_t last) {
  std::vector<double> latency_us;
  std::size_t missed = 0, frames = 0;
  for (std::uint64_t s = first; s < last && s + 1 < bus.arrived().size(); ++s) {
    if (bus.arrived()[s] == 0 || bus.arrived()[s + 1] == 0) continue;
    ++frames;
    const auto answer = bus.answered()[s];
    if (answer == 0 || answer > bus.arrived()[s + 1]) ++missed;
    if (answer != 0) latency_us.push_back(static_cast<double>(answer - bus.arrived()[s]) * 1e-3);
  }
  std::sort(latency_us.begin(), latency_us.end());
  auto at = [&](double q) {
    return latency_us.empty() ? 0.0
                              : latency_us[static_cast<std::size_t>(q * static_cast<double>(latency_us.size() - 1))];
  };
  std::printf("%s, %.0f Hz: median %.0f us, p99 %.0f us, max %.0f us, missed %zu of %zu periods\n", mode, rate, at(0.5),
              at(0.99), latency_us.empty() ? 0.0 : latency_us.back(), missed, frames);
}

int run(bool composed, double rate, double seconds) {
  const std::string ns = "/hebi_latency_" + std::to_string(::getpid()) + "_" + std::to_string(static_cast<int>(rate));
  const double period = 1.0 / rate;
  const auto capacity = static_cast<std::size_t>((seconds + 30.0) * rate);
  TimingBus* bus = nullptr;
  hal::HalComponent hal(
      LifecycleNode::Options{"hal", ns, {find_config_file("params/hal.yaml")}, {"command_lifetime:=0.1"}},
      [&](hal::HalComponent&) {
        std::vector<std::uint16_t> ids;
        for (std::uint16_t id = 1; id <= 16; ++id) ids.push_back(id);
        hal::HebiBusSettings settings;
        settings.imitation = true;
        settings.feedback_frequency = rate;
        auto b = std::make_unique<TimingBus>(std::make_unique<hal::HebiModuleBus>(settings, ids), capacity);
        bus = b.get();
        return b;
      });
  if (hal.trigger(Transition::kConfigure).callback_return != CallbackReturn::kSuccess ||
      hal.trigger(Transition::kActivate).callback_return != CallbackReturn::kSuccess) {
    std::fprintf(stderr, "hebi_loop_latency: the HAL did not come up: %s\n", hal.last_error().c_str());
    return 1;
  }
  const std::string controller_params = find_config_file("params/controller.yaml");
  const std::string period_override = "control_period:=" + std::to_string(period);
  std::unique_ptr<controller::ControllerComponent> controller;
  pid_t child = -1;
  if (composed) {
    controller = std::make_unique<controller::ControllerComponent>(
        LifecycleNode::Options{"controller", ns, {controller_params}, {period_override}});
    controller->trigger(Transition::kConfigure);
    controller->trigger(Transition::kActivate);
  } else {
    const std::string exe = executable_dir() + "/snake_controller";  // built and installed beside this one
    child = spawn_process({exe, "--autostart", "--ros-args", "-r", "__ns:=" + ns, "-r", "__node:=controller",
                           "--params-file", controller_params, "-p", period_override},
                          "/tmp/hebi_loop_latency_controller.log");
  }
  // 2 s for the controller to come up and the gait to blend in, then the measured window.
  std::this_thread::sleep_for(std::chrono::seconds(3));
  const std::uint64_t first = hal.counters().feedback_frames;
  std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
  const std::uint64_t last = hal.counters().feedback_frames;
  hal.trigger(Transition::kDeactivate);
  report(composed ? "composed" : "processes", rate, *bus, first, last);
  if (child > 0) {
    ::kill(child, SIGTERM);
    wait_process(child);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> modes;
  double seconds = 10.0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "composed" || a == "processes")
      modes.push_back(a);
    else
      seconds = std::stod(a);
  }
  if (modes.empty()) modes = {"composed", "processes"};
  for (const auto& mode : modes)
    for (double rate : {200.0, 1000.0})
      if (int code = run(mode == "composed", rate, seconds)) return code;
  return 0;
}
