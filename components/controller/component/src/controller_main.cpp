// snake_controller: the controller component as its own process (see controller_component.hpp).
#include "snake_dc/controller/controller_component.hpp"
#include "snake_dc/runtime/component_main.hpp"

int main(int argc, char** argv) {
  return snake_dc::runtime::run_component(argc, argv, "controller", [](auto options) {
    return std::make_unique<snake_dc::controller::ControllerComponent>(std::move(options));
  });
}
