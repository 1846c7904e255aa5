#include <stdexcept>

#include "snake_dc/hal/hebi_bus_factory.hpp"

namespace snake_dc::hal {

bool hebi_bus_built() { return false; }

std::unique_ptr<ModuleBus> make_hebi_bus(const HebiBusSettings&, std::vector<std::uint16_t>) {
  throw std::runtime_error(
      "bus 'hebi': this build has no HEBI bus (HEBI's C API was not found when it was built); build with "
      "-DSNAKE_DC_HEBI=ON -DHEBI_ROOT=<HEBI C API folder> (docs/hardware.md)");
}

}  // namespace snake_dc::hal
