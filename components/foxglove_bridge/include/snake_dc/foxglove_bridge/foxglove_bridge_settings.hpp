#pragma once
/// The Foxglove bridge's settings and the one table that declares them as ROS 2 parameters.

#include <string>

#include "snake_dc/runtime/parameter_table.hpp"

namespace snake_dc::foxglove {

struct FoxgloveBridgeSettings {
  std::string address = "127.0.0.1";  ///< listen address (loopback by default: nothing leaves the machine)
  int port = 8765;                    ///< listen port (foxglove_bridge's); 0 = any free one
  std::string www_dir;                ///< the page's folder; "" = the installed one (share/snake_dc/www)
  int client_queue = 256;             ///< frames queued per client before its oldest message goes
  double time_rate = 20.0;            ///< time messages (the /clock) per second of wall time, Hz
  double max_rate = 60.0;             ///< messages per channel per second of wall time, Hz (0: all)
  bool client_publish = true;         ///< clients may publish cmd_vel, gait and joy
};

/// Name, member, description (units), range and liveness of every bridge parameter.
const runtime::ParameterTable<FoxgloveBridgeSettings>& foxglove_bridge_parameter_table();

/// The bridge's parameter declarations (the table's).
runtime::ParameterDeclarations declare_foxglove_bridge_parameters();

}  // namespace snake_dc::foxglove
