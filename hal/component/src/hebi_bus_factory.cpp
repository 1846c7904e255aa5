#include "snake_dc/hal/hebi_bus_factory.hpp"

#include "snake_dc/hal/hebi_module_bus.hpp"

namespace snake_dc::hal {

std::unique_ptr<ModuleBus> make_hebi_bus(const HebiBusSettings& settings, std::vector<std::uint16_t> ids) {
  return std::make_unique<HebiModuleBus>(settings, std::move(ids));
}

}  // namespace snake_dc::hal
