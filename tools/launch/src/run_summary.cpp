#include "snake_dc/launch/run_summary.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace snake_dc::launch {
namespace {

// Six significant digits, as the run summary has always been written (the shortest text of the
// rounded double is that text, so nlohmann prints it unchanged).
nlohmann::ordered_json number(double v) {
  if (!std::isfinite(v)) return nullptr;
  char text[32];
  std::snprintf(text, sizeof(text), "%.6g", v);
  return std::strtod(text, nullptr);
}

}  // namespace

double RunSummary::displacement_m() const { return std::hypot(displacement_xy_m[0], displacement_xy_m[1]); }
double RunSummary::real_time_factor() const { return wall_time_s > 0 ? sim_time_s / wall_time_s : 0.0; }
double RunSummary::mean_velocity_m_s() const { return sim_time_s > 0 ? displacement_m() / sim_time_s : 0.0; }

std::string run_summary_json(const RunSummary& s) {
  nlohmann::ordered_json j;
  j["name"] = s.name;
  j["strategy"] = s.strategy;
  j["sim_time_s"] = number(s.sim_time_s);
  j["wall_time_s"] = number(s.wall_time_s);
  j["real_time_factor"] = number(s.real_time_factor());
  j["displacement_m"] = number(s.displacement_m());
  j["displacement_xy_m"] = {number(s.displacement_xy_m[0]), number(s.displacement_xy_m[1])};
  j["mean_velocity_m_s"] = number(s.mean_velocity_m_s());
  j["path_length_m"] = number(s.path_length_m);
  j["absition_frame"] = s.absition_frame;
  j["mode_switches"] = s.mode_switches;
  j["dc_episodes"] = s.dc_episodes;
  j["window_seconds_in_mode"] = nlohmann::ordered_json::object();
  for (const auto& [mode, seconds] : s.window_seconds_in_mode) j["window_seconds_in_mode"][mode] = number(seconds);
  j["thresholds"]["lateral"] = {number(s.lateral_thresholds[0]), number(s.lateral_thresholds[1])};
  j["thresholds"]["dorsal"] = {number(s.dorsal_thresholds[0]), number(s.dorsal_thresholds[1])};
  j["rejected"] = nlohmann::ordered_json::object();
  for (const auto& [counter, count] : s.rejected) j["rejected"][counter] = count;
  j["ground_truth_samples"] = s.ground_truth_samples;
  j["interrupted"] = s.interrupted;
  j["nodes"] = nlohmann::ordered_json::object();
  for (const auto& n : s.nodes)
    j["nodes"][n.name] = {{"faults", n.faults}, {"respawns", n.respawns}, {"reactivations", n.reactivations}};
  if (s.traverse) {
    const TraverseRecord& t = *s.traverse;
    j["traverse"] = {{"status", t.status},
                     {"outcome", t.outcome},
                     {"message", t.message},
                     {"distance_made_good_m", number(t.distance_made_good)},
                     {"distance_remaining_m", number(t.distance_remaining)},
                     {"distance_travelled_m", number(t.distance_travelled)},
                     {"elapsed_s", number(t.elapsed)},
                     {"feedback_messages", t.feedback}};
  }
  j["files"] = nlohmann::ordered_json::object();
  for (const auto& [file, topics] : s.files) {
    j["files"][file] = nlohmann::ordered_json::object();
    for (const auto& [topic, t] : topics) j["files"][file][topic] = {{"type", t.type}, {"messages", t.messages}};
  }
  return j.dump(2) + "\n";
}

void write_run_summary(const std::string& path, const RunSummary& summary) {
  std::ofstream out(path);
  out << run_summary_json(summary);
  if (!out) throw std::runtime_error("cannot write the run summary to '" + path + "'");
}

}  // namespace snake_dc::launch
