#pragma once
// The benchmarks' drive: the control core's serpenoid with zero torque (open loop), set points
// sent to every module every 5 physics steps (the 5 ms control period at 1 ms).

#include <cstdint>
#include <vector>

#include "snake_dc/controller/directional_compliance_controller.hpp"
#include "snake_dc/sim/snake_simulator.hpp"

namespace snake_dc::benchmarks {

class OpenLoopSerpenoid {
 public:
  explicit OpenLoopSerpenoid(sim::SnakeSimulator& simulator)
      : simulator_(simulator), controller_(params(simulator)), zero_(Eigen::VectorXd::Zero(16)), commands_(16) {}

  /// One physics step, after new set points when a control period begins.
  void step() {
    if (steps_++ % kControlEvery == 0) {
      controller_.step(simulator_.time(), zero_, zero_);
      for (int i = 0; i < 16; ++i)
        commands_[static_cast<std::size_t>(i)] = {static_cast<std::uint16_t>(i + 1), modules::ModuleMode::kPosition,
                                                  controller_.setpoints()[i], 0.0, 7.0};
      simulator_.apply_commands(commands_);
    }
    simulator_.step();
  }

 private:
  static constexpr long kControlEvery = 5;
  static controller::ControllerParams params(const sim::SnakeSimulator& simulator) {
    controller::ControllerParams p;
    p.planar = simulator.planar();
    p.strategy = controller::Strategy::kNominal;
    return p;
  }
  sim::SnakeSimulator& simulator_;
  controller::DirectionalComplianceController controller_;
  Eigen::VectorXd zero_;
  std::vector<modules::RawCommand> commands_;
  long steps_ = 0;
};

}  // namespace snake_dc::benchmarks
