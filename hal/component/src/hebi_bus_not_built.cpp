#include <stdexcept>

#include "snake_dc/hal/hebi_bus_factory.hpp"

namespace snake_dc::hal {

// Weak: a program that links hebi_bus_factory.cpp (snake_hal, where the build has the HEBI bus)
// replaces it. Every other program (snake_launch --single-process, snake_experiment, the tests)
// keeps libhebi out of its process: libhebi.so.2 exports its own instantiations of libstdc++'s
// templates, which then stand in for DART's (std::regex: std::bad_cast in the simulator's configure).
__attribute__((weak)) std::unique_ptr<ModuleBus> make_hebi_bus(const HebiBusSettings&, std::vector<std::uint16_t>) {
#ifdef SNAKE_DC_HAVE_HEBI
  throw std::runtime_error(
      "bus 'hebi': the HEBI bus runs in snake_hal's own process only (libhebi's C++ symbols break DART's "
      "beside it): run the HAL as a process of its own, not composed (docs/hardware.md)");
#else
  throw std::runtime_error(
      "bus 'hebi': this build has no HEBI bus (HEBI's C API was not found when it was built); build with "
      "-DSNAKE_DC_HEBI=ON -DHEBI_ROOT=<HEBI C API folder> (docs/hardware.md)");
#endif
}

}  // namespace snake_dc::hal
