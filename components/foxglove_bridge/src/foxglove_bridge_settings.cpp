#include "snake_dc/foxglove_bridge/foxglove_bridge_settings.hpp"

namespace snake_dc::foxglove {
namespace {

using runtime::member;
using S = FoxgloveBridgeSettings;

runtime::ParameterTable<FoxgloveBridgeSettings> make_table() {
  runtime::ParameterTable<FoxgloveBridgeSettings> t;
  t.add("address", member(&S::address), "listen address (127.0.0.1: this machine only)");
  t.add("port", member(&S::port), "listen port; 0 = any free port (logged)").range(0.0, 65535.0);
  t.add("www_dir", member(&S::www_dir), "folder of the page served at http://ADDRESS:PORT/; empty: the installed one");
  t.add("client_queue", member(&S::client_queue), "frames queued per client before its oldest message is dropped")
      .range(1.0, 1e6);
  t.add("time_rate", member(&S::time_rate), "time messages (sim time) per second, Hz").range(0.1, 1000.0);
  t.add("max_rate", member(&S::max_rate),
        "messages forwarded per channel per second of wall time, Hz (0: every one); a lockstep run "
        "outpaces any screen")
      .range(0.0, 100000.0);
  t.add("client_publish", member(&S::client_publish),
        "clients may publish cmd_vel, gait, goal_pose and joy (Foxglove's Teleop panel and publish tools, the page's "
        "controls)");
  return t;
}

}  // namespace

const runtime::ParameterTable<FoxgloveBridgeSettings>& foxglove_bridge_parameter_table() {
  static const auto table = make_table();
  return table;
}

runtime::ParameterDeclarations declare_foxglove_bridge_parameters() {
  return foxglove_bridge_parameter_table().declarations();
}

}  // namespace snake_dc::foxglove
