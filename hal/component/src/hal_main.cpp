// snake_hal: the HAL component as its own process (see hal_component.hpp).
#include "snake_dc/hal/hal_component.hpp"
#include "snake_dc/runtime/component_main.hpp"

int main(int argc, char** argv) {
  return snake_dc::runtime::run_component(argc, argv, "hal", [](auto options) {
    return std::make_unique<snake_dc::hal::HalComponent>(std::move(options));
  });
}
