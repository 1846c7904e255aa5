#include "snake_dc/experiment/trial_record.hpp"

#include <iomanip>
#include <sstream>

namespace snake_dc::experiment {

std::string encode_trial_record(const TrialResult& r) {
  std::ostringstream s;
  s << std::setprecision(17);
  std::string error = r.error;
  for (auto& c : error)
    if (c == '\n') c = ' ';
  s << "R " << r.spec.index << "\n";
  s << "error " << error << "\n";
  s << "start " << r.start_x << " " << r.start_y << " " << r.start_heading << "\n";
  s << "stats " << r.mode_switches << " " << r.mode_time[0] << " " << r.mode_time[1] << " " << r.mode_time[2] << " "
    << r.lateral_offset << " " << r.dorsal_offset << " " << r.absition_peak[0] << " " << r.absition_peak[1] << " "
    << r.mean_amplitude[0] << " " << r.mean_amplitude[1] << " " << r.rejected_commands << " " << r.sim_seconds << " "
    << r.wall_seconds << " " << r.self_contact_time << "\n";
  s << "body " << r.body.self_contact_episodes << " " << r.body.lift_time << " " << r.body.roll_peak << " "
    << r.body.roll_mean << " " << r.body.amplitude_peak << " " << r.body.heading_change << " " << r.body.roll_travel
    << "\n";
  s << "odometry " << r.odometry.position_error << " " << r.odometry.heading_error << " " << r.odometry.travel << " "
    << r.odometry.coverage << " " << r.odometry.sigma << "\n";
  s << "goal " << r.goal.sent << " " << (r.goal.outcome.empty() ? "-" : r.goal.outcome) << " " << r.goal.distance << " "
    << r.goal.bearing << " " << r.goal.time << " " << r.goal.odometry_remaining << " " << r.goal.true_remaining << " "
    << r.goal.true_closest << " " << r.goal.true_path << "\n";
  s << "trajectory " << r.trajectory.size() << "\n";
  for (const auto& p : r.trajectory) s << p.t << " " << p.x << " " << p.y << " " << p.z << "\n";
  s << "amplitude " << r.amplitude_trace.size() << "\n";
  for (double a : r.amplitude_trace) s << a << "\n";
  s << "end\n";
  return s.str();
}

bool decode_trial_record(const std::string& first_line, std::istream& in, TrialResult& r) {
  std::istringstream head(first_line);
  std::string tag;
  if (!(head >> tag >> r.spec.index) || tag != "R") return false;
  std::string line;
  if (!std::getline(in, line) || line.rfind("error ", 0) != 0) return false;
  r.error = line.substr(6);
  if (!(in >> tag >> r.start_x >> r.start_y >> r.start_heading) || tag != "start") return false;
  if (!(in >> tag >> r.mode_switches >> r.mode_time[0] >> r.mode_time[1] >> r.mode_time[2] >> r.lateral_offset >>
        r.dorsal_offset >> r.absition_peak[0] >> r.absition_peak[1] >> r.mean_amplitude[0] >> r.mean_amplitude[1] >>
        r.rejected_commands >> r.sim_seconds >> r.wall_seconds >> r.self_contact_time) ||
      tag != "stats")
    return false;
  if (!(in >> tag >> r.body.self_contact_episodes >> r.body.lift_time >> r.body.roll_peak >> r.body.roll_mean >>
        r.body.amplitude_peak >> r.body.heading_change >> r.body.roll_travel) ||
      tag != "body")
    return false;
  if (!(in >> tag >> r.odometry.position_error >> r.odometry.heading_error >> r.odometry.travel >>
        r.odometry.coverage >> r.odometry.sigma) ||
      tag != "odometry")
    return false;
  if (!(in >> tag >> r.goal.sent >> r.goal.outcome >> r.goal.distance >> r.goal.bearing >> r.goal.time >>
        r.goal.odometry_remaining >> r.goal.true_remaining >> r.goal.true_closest >> r.goal.true_path) ||
      tag != "goal")
    return false;
  if (r.goal.outcome == "-") r.goal.outcome.clear();
  std::size_t n = 0;
  if (!(in >> tag >> n) || tag != "trajectory") return false;
  r.trajectory.resize(n);
  for (auto& p : r.trajectory)
    if (!(in >> p.t >> p.x >> p.y >> p.z)) return false;
  if (!(in >> tag >> n) || tag != "amplitude") return false;
  r.amplitude_trace.resize(n);
  for (auto& a : r.amplitude_trace)
    if (!(in >> a)) return false;
  in >> tag;
  std::getline(in, line);
  return tag == "end";
}

}  // namespace snake_dc::experiment
