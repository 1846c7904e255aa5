// snake_sim: the simulator component as its own process (see simulator_component.hpp).
#include "snake_dc/runtime/component_main.hpp"
#include "snake_dc/sim/simulator_component.hpp"

int main(int argc, char** argv) {
  return snake_dc::runtime::run_component(argc, argv, "sim", [](auto options) {
    return std::make_unique<snake_dc::sim::SimulatorComponent>(std::move(options));
  });
}
