#pragma once
/// Finding HEBI modules on the network (HEBI's lookup), and the check that makes it safe to run.

#include <string>
#include <vector>

struct HebiLookup_;  // HEBI's opaque lookup handle (hebi.h)

namespace snake_dc::hal {

/// One module the lookup found.
struct HebiModuleEntry {
  std::string family, name, mac;  ///< mac as "aa:bb:cc:dd:ee:ff"
};

/// Empty when the lookup can run; else why not. libhebi 2.0.0 crashes (SIGSEGV) in its lookup on a
/// host with no interface it would use, so the bus and snakectl ask this first.
std::string hebi_lookup_unavailable_reason();

/// Every module the lookup finds within `timeout_s` (throws std::runtime_error naming the reason
/// when the lookup cannot run).
std::vector<HebiModuleEntry> hebi_lookup(double timeout_s);

/// Every module a running lookup knows of now.
std::vector<HebiModuleEntry> hebi_lookup_entries(::HebiLookup_* lookup);

}  // namespace snake_dc::hal
