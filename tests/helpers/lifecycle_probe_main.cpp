#include "lifecycle_probe.hpp"
#include "snake_dc/runtime/component_main.hpp"

int main(int argc, char** argv) {
  return snake_dc::runtime::run_component(argc, argv, "probe", [](auto options) {
    return std::make_unique<snake_dc::test::LifecycleProbe>(std::move(options));
  });
}
