#include "hebi_commands.hpp"

#include <iomanip>
#include <iostream>

#ifdef SNAKE_DC_HAVE_HEBI
#include "snake_dc/hal/hebi_lookup.hpp"
#include "snake_dc/hal/hebi_module_bus.hpp"
#endif

namespace snake_dc::snakectl {

int hebi_lookup_command(double timeout_s) {
#ifdef SNAKE_DC_HAVE_HEBI
  try {
    const auto modules = hal::hebi_lookup(timeout_s);
    if (modules.empty()) {
      std::cerr << "snakectl: no HEBI module answered within " << timeout_s << " s (HEBI C API "
                << hal::hebi_library_version() << "): are the modules powered and on this host's network?\n";
      return 1;
    }
    std::cout << std::left << std::setw(22) << "family" << std::setw(22) << "name"
              << "mac\n";
    for (const auto& m : modules) std::cout << std::setw(22) << m.family << std::setw(22) << m.name << m.mac << "\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "snakectl: " << e.what() << "\n";
    return 1;
  }
#else
  (void)timeout_s;
  std::cerr << "snakectl: this build has no HEBI bus (HEBI's C API was not found when it was built); build with "
               "-DSNAKE_DC_HEBI=ON -DHEBI_ROOT=<HEBI C API folder> (docs/hardware.md)\n";
  return 1;
#endif
}

}  // namespace snake_dc::snakectl
