#include "snake_dc/foxglove_bridge/foxglove_bridge_settings.hpp"

namespace snake_dc::foxglove {
namespace {

runtime::ParameterTable<FoxgloveBridgeSettings> make_table() {
  runtime::ParameterTable<FoxgloveBridgeSettings> t;
  t.add(
      "address", [](auto& s) -> auto& { return s.address; }, "listen address (127.0.0.1: this machine only)");
  t.add(
       "port", [](auto& s) -> auto& { return s.port; }, "listen port; 0 = any free port (logged)")
      .range(0.0, 65535.0);
  t.add(
      "www_dir", [](auto& s) -> auto& { return s.www_dir; },
      "folder of the page served at http://ADDRESS:PORT/; empty: the installed one");
  t.add(
       "client_queue", [](auto& s) -> auto& { return s.client_queue; },
       "frames queued per client before its oldest message is dropped")
      .range(1.0, 1e6);
  t.add(
       "time_rate", [](auto& s) -> auto& { return s.time_rate; }, "time messages (sim time) per second, Hz")
      .range(0.1, 1000.0);
  t.add(
       "max_rate", [](auto& s) -> auto& { return s.max_rate; },
       "messages forwarded per channel per second of wall time, Hz (0: every one); a lockstep run "
       "outpaces any screen")
      .range(0.0, 100000.0);
  t.add(
      "client_publish", [](auto& s) -> auto& { return s.client_publish; },
      "clients may publish cmd_vel, gait and joy (Foxglove's Teleop panel, the page's controls)");
  return t;
}

}  // namespace

const runtime::ParameterTable<FoxgloveBridgeSettings>& foxglove_bridge_parameter_table() {
  static const auto table = make_table();
  return table;
}

}  // namespace snake_dc::foxglove
