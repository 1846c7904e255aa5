#pragma once
/// What the HAL's hebi.* parameters say about the HEBI bus (HebiModuleBus, hal/hebi): which group of
/// modules, and the rates HEBI's library runs it at.

#include <string>
#include <vector>

namespace snake_dc::hal {

struct HebiBusSettings {
  bool imitation = false;  ///< HEBI's imitation group (commands come back as feedback), no lookup
  std::string family =
      "*";  ///< the modules' family as HEBI's tools show it ("*": any, as snakelib_ros2 looks up the SEA Snake)
  std::vector<std::string> names;     ///< module names head to tail (they fix the module order)
  double lookup_timeout = 5.0;        ///< how long the lookup may take to find every name, s
  double feedback_frequency = 200.0;  ///< the group's feedback rate, Hz
  double command_lifetime = 0.25;     ///< the modules stop by themselves this long after the last command, s
};

}  // namespace snake_dc::hal
