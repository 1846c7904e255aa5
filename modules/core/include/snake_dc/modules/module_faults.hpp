#pragma once
/// Fault bits of RawFeedback::fault_flags (values are snake_msgs ModuleFeedback FAULT_*; a test
/// checks them, so the pure layers need not include generated DDS types).

#include <cstdint>

namespace snake_dc::modules {

enum ModuleFault : std::uint32_t {
  kFaultNone = 0,
  kFaultOverTemperature = 1,   ///< winding temperature above the module's limit
  kFaultPositionLimit = 2,     ///< output at a hard position limit
  kFaultTorqueLimit = 4,       ///< motor torque at its clamp
  kFaultEncoder = 8,           ///< encoder reading implausible
  kFaultCommandRejected = 16,  ///< the last command was refused (not finite, unknown mode)
  kFaultCommandExpired = 32,   ///< no command within the command lifetime: the module holds where it is
};

}  // namespace snake_dc::modules
