#include "message_printers.hpp"

namespace snake_dc::tools {

void print(YamlWriter& w, const builtin_interfaces::msg::Time& m) {
  w.scalar("sec", m.sec());
  w.scalar("nanosec", m.nanosec());
}

void print(YamlWriter& w, const std_msgs::msg::Header& m) {
  w.open("header");
  w.open("stamp");
  print(w, m.stamp());
  w.close();
  w.text("frame_id", m.frame_id());
  w.close();
}

void print(YamlWriter& w, const sensor_msgs::msg::JointState& m) {
  print(w, m.header());
  w.list("name", m.name());
  w.list("position", m.position());
  w.list("velocity", m.velocity());
  w.list("effort", m.effort());
}

void print(YamlWriter& w, const rosgraph_msgs::msg::Clock& m) {
  w.open("clock");
  print(w, m.clock());
  w.close();
}

void print(YamlWriter& w, const lifecycle_msgs::msg::TransitionEvent& m) {
  w.scalar("timestamp", m.timestamp());
  w.open("transition");
  w.scalar("id", static_cast<int>(m.transition().id()));
  w.text("label", m.transition().label());
  w.close();
  for (const auto& [key, state] :
       {std::pair{"start_state", &m.start_state()}, std::pair{"goal_state", &m.goal_state()}}) {
    w.open(key);
    w.scalar("id", static_cast<int>(state->id()));
    w.text("label", state->label());
    w.close();
  }
}

namespace {
void print_plane_gait(YamlWriter& w, const std::string& key, const snake_msgs::msg::PlaneGait& g) {
  w.open(key);
  w.scalar("amplitude", g.amplitude());
  w.scalar("spatial_frequency", g.spatial_frequency());
  w.scalar("temporal_frequency", g.temporal_frequency());
  w.scalar("offset", g.offset());
  w.scalar("phase", g.phase());
  w.close();
}

void print_plane_state(YamlWriter& w, const std::string& key, const snake_msgs::msg::PlaneState& p) {
  static const char* modes[] = {"NC", "PDC", "NDC"};
  w.open(key);
  w.scalar("friction_offset", p.friction_offset());
  if (p.windows().empty())
    w.scalar("windows", "[]");
  else
    w.open("windows");
  for (const auto& win : p.windows()) {
    w.item();
    w.scalar("  id", win.id());
    w.scalar("  s_left", win.s_left());
    w.scalar("  s_right", win.s_right());
    w.scalar("  nominal_amplitude", win.nominal_amplitude());
    w.scalar("  amplitude", win.amplitude());
    w.scalar("  amplitude_rate", win.amplitude_rate());
    w.scalar("  force", win.force());
    w.scalar("  absition", win.absition());
    w.scalar("  mode", std::string(win.mode() < 3 ? modes[win.mode()] : "?"));
  }
  if (!p.windows().empty()) w.close();
  w.close();
}
}  // namespace

void print(YamlWriter& w, const snake_msgs::msg::GaitCommand& m) {
  print(w, m.header());
  w.text("strategy", m.strategy());
  w.flag("planar", m.planar());
  print_plane_gait(w, "lateral", m.lateral());
  print_plane_gait(w, "dorsal", m.dorsal());
}

void print(YamlWriter& w, const snake_msgs::msg::JointCommand& m) {
  print(w, m.header());
  w.list("name", m.name());
  w.list("position", m.position());
  w.list("velocity", m.velocity());
  w.list("effort", m.effort());
}

void print(YamlWriter& w, const snake_msgs::msg::ControllerState& m) {
  print(w, m.header());
  w.text("strategy", m.strategy());
  w.scalar("gait_time", m.gait_time());
  w.flag("holding", m.holding());
  w.scalar("rejected_joint_states", m.rejected_joint_states());
  print_plane_state(w, "lateral", m.lateral());
  print_plane_state(w, "dorsal", m.dorsal());
  w.list("position_setpoints", m.position_setpoints());
  w.list("external_torque", m.external_torque());
}

void print(YamlWriter& w, const snake_msgs::msg::ModuleFeedbackArray& m) {
  print(w, m.header());
  w.scalar("sequence_number", m.sequence_number());
  w.open("modules");
  for (const auto& f : m.modules()) {
    w.item();
    w.scalar("  id", f.id());
    w.scalar("  output_angle", f.output_angle());
    w.scalar("  spring_deflection", f.spring_deflection());
    w.scalar("  motor_angle", f.motor_angle());
    w.scalar("  velocity", f.velocity());
    w.scalar("  temperature", f.temperature());
    w.scalar("  fault_flags", f.fault_flags());
    w.scalar("  rejected_commands", f.rejected_commands());
  }
  w.close();
}

void print(YamlWriter& w, const snake_msgs::msg::ModuleCommandArray& m) {
  print(w, m.header());
  w.scalar("feedback_sequence_number", m.feedback_sequence_number());
  w.open("modules");
  for (const auto& c : m.modules()) {
    w.item();
    w.scalar("  id", c.id());
    w.scalar("  mode", static_cast<int>(c.mode()));
    w.scalar("  position", c.position());
    w.scalar("  velocity", c.velocity());
    w.scalar("  torque_limit", c.torque_limit());
  }
  w.close();
}

void print(YamlWriter& w, const snake_msgs::msg::BodyState& m) {
  print(w, m.header());
  w.open("geometric_center");
  w.scalar("x", m.geometric_center().x());
  w.scalar("y", m.geometric_center().y());
  w.scalar("z", m.geometric_center().z());
  w.close();
  w.open("center_velocity");
  w.scalar("x", m.center_velocity().x());
  w.scalar("y", m.center_velocity().y());
  w.scalar("z", m.center_velocity().z());
  w.close();
  w.scalar("contact_count", m.contact_count());
  w.scalar("link_count", m.link_poses().size());
}

void print(YamlWriter& w, const diagnostic_msgs::msg::DiagnosticArray& m) {
  print(w, m.header());
  w.open("status");
  for (const auto& s : m.status()) {
    w.item();
    w.scalar("  level", static_cast<int>(s.level()));  // 0 OK, 1 WARN, 2 ERROR, 3 STALE
    w.text("  name", s.name());
    w.text("  message", s.message());
    w.text("  hardware_id", s.hardware_id());
    w.open("  values");
    for (const auto& kv : s.values()) {
      w.item();
      w.text("  key", kv.key());
      w.text("  value", kv.value());
    }
    w.close();
  }
  w.close();
}

void print(YamlWriter& w, const snake_msgs::action::Traverse_Goal& m) {
  w.open("target");
  w.scalar("x", m.target().x());
  w.scalar("y", m.target().y());
  w.scalar("z", m.target().z());
  w.close();
  w.flag("relative", m.relative());
  w.scalar("tolerance", m.tolerance());
  w.scalar("timeout", m.timeout());
}

void print(YamlWriter& w, const snake_msgs::action::Traverse_Feedback& m) {
  const auto numbers = [](const std::vector<std::uint8_t>& v) { return std::vector<int>(v.begin(), v.end()); };
  w.scalar("distance_remaining", m.distance_remaining());
  w.scalar("progress", m.progress());
  w.scalar("heading_error", m.heading_error());
  w.scalar("distance_travelled", m.distance_travelled());
  w.scalar("elapsed", m.elapsed());
  w.list("lateral_modes", numbers(m.lateral_modes()));
  w.list("dorsal_modes", numbers(m.dorsal_modes()));
  w.flag("jammed", m.jammed());
  w.scalar("jammed_time", m.jammed_time());
}

void print(YamlWriter& w, const snake_msgs::action::Traverse_Result& m) {
  w.scalar("outcome", static_cast<int>(m.outcome()));
  w.scalar("distance_made_good", m.distance_made_good());
  w.scalar("distance_remaining", m.distance_remaining());
  w.scalar("distance_travelled", m.distance_travelled());
  w.scalar("elapsed", m.elapsed());
  w.text("message", m.message());
}

}  // namespace snake_dc::tools
