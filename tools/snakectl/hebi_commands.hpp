#pragma once
/// snakectl hebi: HEBI modules on the network, as HEBI's own tools list them.

namespace snake_dc::snakectl {

/// `snakectl hebi lookup`: every module HEBI's lookup finds within `timeout_s` (family, name, MAC);
/// exit 0 when it found any, 1 with the reason when none (or the lookup cannot run).
int hebi_lookup_command(double timeout_s);

}  // namespace snake_dc::snakectl
