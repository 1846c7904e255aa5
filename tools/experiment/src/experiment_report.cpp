#include "snake_dc/experiment/experiment_report.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace snake_dc::experiment {
namespace {

namespace fs = std::filesystem;

/// `path` from the config folder it is in ("experiments/rock_pile.yaml"), else absolute: the same
/// wherever the study ran (a clone elsewhere, a cluster node).
std::string config_relative(const std::string& path) {
  const fs::path p = fs::absolute(path).lexically_normal();
  for (fs::path up = p.parent_path(); !up.empty() && up != up.parent_path(); up = up.parent_path())
    if (up.filename() == "config") return p.lexically_relative(up).string();
  return p.string();
}

}  // namespace

std::vector<StrategySummary> summarize(const ExperimentConfig& config, const std::vector<TrialResult>& results) {
  std::vector<StrategySummary> out;
  for (const auto strategy : config.strategies) {
    StrategySummary s;
    s.strategy = strategy;
    std::vector<double> v;
    std::vector<double> pose_sum(static_cast<std::size_t>(config.poses), 0.0);
    std::vector<int> pose_count(static_cast<std::size_t>(config.poses), 0);
    double mode_total = 0;
    for (const auto& r : results) {
      if (r.spec.strategy != strategy) continue;
      if (!r.error.empty()) {
        ++s.failed;
        continue;
      }
      ++s.trials;
      v.push_back(r.metrics.mean_velocity);
      s.mean_displacement += r.metrics.displacement;
      pose_sum[static_cast<std::size_t>(r.spec.pose)] += r.metrics.mean_velocity;
      ++pose_count[static_cast<std::size_t>(r.spec.pose)];
      s.mean_mode_switches += static_cast<double>(r.mode_switches);
      s.mean_jams += r.metrics.jams;
      s.mean_jammed_time += r.metrics.jammed_time;
      s.mean_self_contact_time += r.self_contact_time;
      s.mean_self_contact_episodes += r.body.self_contact_episodes;
      s.mean_lift_time += r.body.lift_time;
      s.mean_roll_peak += r.body.roll_peak;
      s.mean_amplitude_peak += r.body.amplitude_peak;
      for (int p = 0; p < 2; ++p) {
        s.mean_absition_peak[p] += r.absition_peak[p];
        s.mean_amplitude[p] += r.mean_amplitude[p];
      }
      for (int m = 0; m < 3; ++m) {
        s.mode_fraction[m] += r.mode_time[m];
        mode_total += r.mode_time[m];
      }
    }
    if (s.trials > 0) {
      const double n = s.trials;
      for (double x : v) s.mean_velocity += x / n;
      for (double x : v) s.std_velocity += (x - s.mean_velocity) * (x - s.mean_velocity);
      s.std_velocity = s.trials > 1 ? std::sqrt(s.std_velocity / (n - 1)) : 0.0;
      s.mean_displacement /= n;
      s.mean_mode_switches /= n;
      s.mean_jams /= n;
      s.mean_jammed_time /= n;
      s.mean_self_contact_time /= n;
      s.mean_self_contact_episodes /= n;
      s.mean_lift_time /= n;
      s.mean_roll_peak /= n;
      s.mean_amplitude_peak /= n;
      for (int p = 0; p < 2; ++p) {
        s.mean_absition_peak[p] /= n;
        s.mean_amplitude[p] /= n;
      }
    }
    for (int m = 0; m < 3; ++m) s.mode_fraction[m] = mode_total > 0 ? s.mode_fraction[m] / mode_total : 0.0;
    for (std::size_t p = 0; p < pose_sum.size(); ++p)
      s.pose_mean_velocity.push_back(pose_count[p] ? pose_sum[p] / pose_count[p] : NAN);
    out.push_back(s);
  }
  return out;
}

void write_report(const std::string& dir, const ExperimentConfig& config, const std::vector<TrialResult>& results) {
  fs::create_directories(fs::path(dir) / "trajectories");
  std::ofstream csv(fs::path(dir) / "trials.csv");
  csv << "index,strategy,pose,trial,start_seed,noise_seed,start_x,start_y,start_heading,displacement,mean_velocity,"
         "path_length,jams,jammed_time,mode_switches,time_nc,time_pdc,time_ndc,lateral_offset,dorsal_offset,"
         "absition_peak_lateral,absition_peak_dorsal,mean_amplitude_lateral,mean_amplitude_dorsal,"
         "self_contact_time,self_contact_episodes,lift_time,roll_peak,roll_mean,amplitude_peak,heading_change,roll_"
         "travel,odom_position_error,odom_heading_error,odom_travel,odom_coverage,odom_sigma,rejected_commands,"
         "goal_outcome,goal_distance,goal_bearing,goal_time,goal_odometry_remaining,goal_true_remaining,"
         "goal_true_closest,goal_true_path,sim_seconds,error\n";
  csv << std::setprecision(9);
  for (const auto& r : results) {
    csv << r.spec.index << "," << controller::to_string(r.spec.strategy) << "," << r.spec.pose << "," << r.spec.trial
        << "," << r.spec.start_seed << "," << r.spec.noise_seed << "," << r.start_x << "," << r.start_y << ","
        << r.start_heading << "," << r.metrics.displacement << "," << r.metrics.mean_velocity << ","
        << r.metrics.path_length << "," << r.metrics.jams << "," << r.metrics.jammed_time << "," << r.mode_switches
        << "," << r.mode_time[0] << "," << r.mode_time[1] << "," << r.mode_time[2] << "," << r.lateral_offset << ","
        << r.dorsal_offset << "," << r.absition_peak[0] << "," << r.absition_peak[1] << "," << r.mean_amplitude[0]
        << "," << r.mean_amplitude[1] << "," << r.self_contact_time << "," << r.body.self_contact_episodes << ","
        << r.body.lift_time << "," << r.body.roll_peak << "," << r.body.roll_mean << "," << r.body.amplitude_peak << ","
        << r.body.heading_change << "," << r.body.roll_travel << "," << r.odometry.position_error << ","
        << r.odometry.heading_error << "," << r.odometry.travel << "," << r.odometry.coverage << "," << r.odometry.sigma
        << "," << r.rejected_commands << "," << r.goal.outcome << "," << r.goal.distance << "," << r.goal.bearing << ","
        << r.goal.time << "," << r.goal.odometry_remaining << "," << r.goal.true_remaining << "," << r.goal.true_closest
        << "," << r.goal.true_path << "," << r.sim_seconds << "," << nlohmann::json(r.error).dump()
        << "\n";  // JSON-quoted
    std::ofstream traj(fs::path(dir) / "trajectories" / (trial_label(r.spec) + ".csv"));
    const bool amplitude = r.amplitude_trace.size() == r.trajectory.size();
    traj << std::setprecision(17) << (amplitude ? "t,cx,cy,cz,a_lateral\n" : "t,cx,cy,cz\n");
    for (std::size_t i = 0; i < r.trajectory.size(); ++i) {
      const auto& s = r.trajectory[i];
      traj << s.t << "," << s.x << "," << s.y << "," << s.z;
      if (amplitude) traj << "," << r.amplitude_trace[i];
      traj << "\n";
    }
  }
  const auto summaries = summarize(config, results);
  std::ofstream json(fs::path(dir) / "summary.json");
  double sim_total = 0;
  for (const auto& r : results) sim_total += r.sim_seconds;
  // nlohmann-json: full round-trip precision, NaN (a strategy with no finished trial) as null.
  nlohmann::ordered_json j;
  j["name"] = config.name;
  j["file"] = config_relative(config.file);
  j["duration"] = config.duration;
  j["poses"] = config.poses;
  j["trials_per_pose"] = config.trials;
  j["pose_seed"] = config.pose_seed;
  j["trial_seed"] = config.trial_seed;
  j["trials"] = results.size();
  j["sim_seconds"] = sim_total;
  j["jam"] = {{"window", config.jam.window}, {"distance", config.jam.distance}};
  j["overrides"] = nlohmann::ordered_json::object();
  for (const auto& [node, list] : config.overrides) j["overrides"][node] = list;
  j["strategies"] = nlohmann::ordered_json::array();
  for (const auto& s : summaries) {
    nlohmann::ordered_json e;
    e["strategy"] = controller::to_string(s.strategy);
    e["trials"] = s.trials;
    e["failed"] = s.failed;
    e["mean_velocity"] = s.mean_velocity;
    e["std_velocity"] = s.std_velocity;
    e["mean_displacement"] = s.mean_displacement;
    e["pose_mean_velocity"] = s.pose_mean_velocity;
    e["mean_mode_switches"] = s.mean_mode_switches;
    e["mean_jams"] = s.mean_jams;
    e["mean_jammed_time"] = s.mean_jammed_time;
    e["mode_fraction"] = {{"nc", s.mode_fraction[0]}, {"pdc", s.mode_fraction[1]}, {"ndc", s.mode_fraction[2]}};
    e["mean_absition_peak"] = {{"lateral", s.mean_absition_peak[0]}, {"dorsal", s.mean_absition_peak[1]}};
    e["mean_self_contact_time"] = s.mean_self_contact_time;
    e["mean_self_contact_episodes"] = s.mean_self_contact_episodes;
    e["mean_lift_time"] = s.mean_lift_time;
    e["mean_roll_peak"] = s.mean_roll_peak;
    e["mean_amplitude_peak"] = s.mean_amplitude_peak;
    e["mean_amplitude"] = {{"lateral", s.mean_amplitude[0]}, {"dorsal", s.mean_amplitude[1]}};
    j["strategies"].push_back(std::move(e));
  }
  json << j.dump(2) << "\n";
  if (!json) throw std::runtime_error("cannot write " + (fs::path(dir) / "summary.json").string());
}

void write_timing(const std::string& dir, const std::vector<TrialResult>& results, double wall_seconds, int jobs) {
  std::ofstream csv(fs::path(dir) / "timing.csv");
  csv << "index,sim_seconds,wall_seconds\n" << std::setprecision(9);
  double wall_total = 0, sim_total = 0;
  for (const auto& r : results) {
    csv << r.spec.index << "," << r.sim_seconds << "," << r.wall_seconds << "\n";
    wall_total += r.wall_seconds;
    sim_total += r.sim_seconds;
  }
  nlohmann::ordered_json j;
  j["wall_seconds"] = wall_seconds;  // this run's, start to end (a resumed run: only its part)
  j["jobs"] = jobs;
  j["trials"] = results.size();
  j["sim_seconds"] = sim_total;
  j["trial_wall_seconds"] = wall_total;  // every trial's, whenever it ran
  std::ofstream(fs::path(dir) / "timing.json") << j.dump(2) << "\n";
  if (!csv) throw std::runtime_error("cannot write " + (fs::path(dir) / "timing.csv").string());
}

std::string summary_table(const std::vector<StrategySummary>& summaries) {
  std::ostringstream s;
  char line[256];
  std::snprintf(
      line, sizeof(line),
      "%-9s %6s %12s %12s %9s %6s %7s %6s %6s %6s %8s %6s %6s %7s %6s %7s %6s  per-pose mean velocity [cm/s]\n",
      "strategy", "trials", "v mean[cm/s]", "v std[cm/s]", "switches", "jams", "jam[s]", "NC", "PDC", "NDC", "|Aint|pk",
      "A mean", "A pk", "self[s]", "self#", "lift[s]", "roll");
  s << line;
  for (const auto& x : summaries) {
    if (x.trials == 0 && x.failed == 0) continue;  // not in this run (--only)
    std::snprintf(
        line, sizeof(line),
        "%-9s %6d %12.2f %12.2f %9.1f %6.1f %7.1f %5.0f%% %5.0f%% %5.0f%% %8.2f %6.2f %6.2f %7.1f %6.1f %7.1f %6.2f ",
        std::string(controller::to_string(x.strategy)).c_str(), x.trials, 100 * x.mean_velocity, 100 * x.std_velocity,
        x.mean_mode_switches, x.mean_jams, x.mean_jammed_time, 100 * x.mode_fraction[0], 100 * x.mode_fraction[1],
        100 * x.mode_fraction[2], x.mean_absition_peak[0], x.mean_amplitude[0], x.mean_amplitude_peak,
        x.mean_self_contact_time, x.mean_self_contact_episodes, x.mean_lift_time, x.mean_roll_peak);
    s << line;
    for (double v : x.pose_mean_velocity) {
      std::snprintf(line, sizeof(line), " %5.2f", 100 * v);
      s << line;
    }
    if (x.failed) s << "  (" << x.failed << " failed)";
    s << "\n";
  }
  return s.str();
}

}  // namespace snake_dc::experiment
