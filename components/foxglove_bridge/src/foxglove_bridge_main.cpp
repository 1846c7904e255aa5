// snake_foxglove_bridge: the Foxglove bridge component as its own process (see foxglove_bridge_component.hpp).
#include "snake_dc/foxglove_bridge/foxglove_bridge_component.hpp"
#include "snake_dc/runtime/component_main.hpp"

int main(int argc, char** argv) {
  return snake_dc::runtime::run_component(argc, argv, "foxglove_bridge", [](auto options) {
    return std::make_unique<snake_dc::foxglove::FoxgloveBridgeComponent>(std::move(options));
  });
}
