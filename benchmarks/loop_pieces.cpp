// The C++ side of benchmarks/python_binding.py: the controller's per-step logic (ControllerLoop,
// default parameters, strategy ds, friction calibration none) and the simulator behind the HAL
// core (default world, one control period per advance), each call timed alone, exactly the calls
// the Python module makes. Prints "controller_step median_ns p99_ns" and "simulator_advance ...".
//   loop_pieces [controller_steps] [simulator_periods]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "snake_dc/controller/controller_loop.hpp"
#include "snake_dc/controller/controller_settings.hpp"
#include "snake_dc/hal/hal_core.hpp"
#include "snake_dc/hal/hal_setup.hpp"
#include "snake_dc/runtime/time_conversions.hpp"
#include "snake_dc/sim/simulator_setup.hpp"

using namespace snake_dc;
using Clock = std::chrono::steady_clock;

namespace {

void print(const char* name, std::vector<double>& ns) {
  std::sort(ns.begin(), ns.end());
  std::printf("%s %.0f %.0f\n", name, ns[ns.size() / 2], ns[static_cast<std::size_t>(0.99 * (ns.size() - 1))]);
}

}  // namespace

int main(int argc, char** argv) {
  const int steps = argc > 1 ? std::stoi(argv[1]) : 200000;
  const int periods = argc > 2 ? std::stoi(argv[2]) : 4000;
  {
    const auto setup = controller::controller_setup_from(
        runtime::Parameters::load(controller::declare_controller_parameters(), {}, "/snake/controller",
                                  {"strategy:=ds", "friction_calibration:=none"}));
    controller::ControllerLoop loop(setup);
    std::vector<double> q(16, 0.0), tau(16), ns;
    ns.reserve(static_cast<std::size_t>(steps));
    for (int k = 0; k < steps; ++k) {
      for (int i = 0; i < 16; ++i) tau[static_cast<std::size_t>(i)] = 0.3 * std::sin(0.01 * k + 0.7 * i);
      const auto t0 = Clock::now();
      const auto gait_time = loop.take_joint_state(0.005 * k, q.data(), 16, tau.data(), 16, false);
      loop.update(*gait_time, q.data(), tau.data());
      volatile double first = loop.core().setpoints()[0];
      (void)first;
      ns.push_back(std::chrono::duration<double, std::nano>(Clock::now() - t0).count());
    }
    print("controller_step", ns);
  }
  {
    const auto ss =
        sim::simulator_setup_from(runtime::Parameters::load(sim::declare_simulator_parameters(), {}, "/snake/sim", {}));
    const auto hs = hal::hal_setup_from(runtime::Parameters::load(hal::declare_hal_parameters(), {}, "/snake/hal", {}));
    sim::SnakeSimulator simulator(ss.world, ss.params);
    hal::HalCore hal(hs.calibration, hs.settings.core);
    hal.reset(0.0);
    hal.set_active(true, 0.0);
    modules::FeedbackFrame feedback;
    hal::JointStates states;
    modules::CommandFrame command;
    std::optional<modules::CommandFrame> immediate;
    std::string error;
    std::vector<double> ns;
    for (int k = 0; k < periods; ++k) {
      simulator.sample_feedback(feedback);
      hal.on_feedback(feedback, simulator.time(), states, error, immediate);
      std::vector<double> setpoints(16, 0.3 * std::sin(0.01 * k));
      if (hal.on_command(states.stamp_ns, setpoints, {}, simulator.time(), command) == hal::CommandResult::kForwarded)
        simulator.apply_commands(command.modules);
      const auto t0 = Clock::now();
      for (int s = 0; s < ss.steps_per_period; ++s) simulator.step();
      ns.push_back(std::chrono::duration<double, std::nano>(Clock::now() - t0).count());
    }
    print("simulator_advance", ns);
  }
  return 0;
}
