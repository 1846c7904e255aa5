#include "snake_dc/experiment/study_folder.hpp"

#include <unistd.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "snake_dc/experiment/trial_metrics.hpp"
#include "snake_dc/experiment/trial_record.hpp"

namespace snake_dc::experiment {
namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The first key (a JSON pointer) where `a` and `b` differ, "" when they do not.
std::string first_difference(const ordered_json& a, const ordered_json& b, const std::string& at = "") {
  if (a.is_object() && b.is_object()) {
    for (const auto& [key, value] : a.items()) {
      if (!b.contains(key)) return at + "/" + key;
      const std::string d = first_difference(value, b[key], at + "/" + key);
      if (!d.empty()) return d;
    }
    for (const auto& [key, value] : b.items())
      if (!a.contains(key)) return at + "/" + key;
    return "";
  }
  return a == b ? "" : (at.empty() ? "/" : at);
}

}  // namespace

Shard parse_shard(const std::string& text) {
  static const std::regex form(R"(([0-9]+)/([0-9]+))");
  std::smatch m;
  if (std::regex_match(text, m, form)) {
    Shard s{std::stoi(m[1]), std::stoi(m[2])};
    if (s.count >= 1 && s.index >= 1 && s.index <= s.count) return s;
  }
  throw StudyFolderError("--shard: expected K/N with 1 <= K <= N (e.g. 3/8), got '" + text + "'");
}

std::vector<TrialSpec> shard_of(const std::vector<TrialSpec>& plan, const Shard& shard) {
  std::vector<TrialSpec> out;
  for (std::size_t p = 0; p < plan.size(); ++p)
    if (static_cast<int>(p % static_cast<std::size_t>(shard.count)) == shard.index - 1) out.push_back(plan[p]);
  return out;
}

std::string study_identity(const ExperimentConfig& c, bool dds) {
  ordered_json j;
  j["name"] = c.name;
  j["file"] = fs::absolute(c.file).lexically_normal().string();
  j["launch_file"] = fs::absolute(c.launch_file).lexically_normal().string();
  j["path"] = dds ? "dds" : "in-process";
  j["duration"] = c.duration;
  j["strategies"] = ordered_json::array();
  for (const auto s : c.strategies) j["strategies"].push_back(controller::to_string(s));
  j["poses"] = c.poses;
  j["pose_seed"] = c.pose_seed;
  j["trials_per_pose"] = c.trials;
  j["trial_seed"] = c.trial_seed;
  j["perturbation"] = {{"pose_jitter", c.perturbation.pose_jitter},
                       {"angle_noise", c.perturbation.angle_noise},
                       {"torque_noise", c.perturbation.torque_noise}};
  j["jam"] = {{"window", c.jam.window}, {"distance", c.jam.distance}};
  j["sample_period"] = c.sample_period;
  j["calibration"] = {{"enabled", c.calibration.enabled},
                      {"world", c.calibration.world},
                      {"cycles", c.calibration.cycles},
                      {"drift", c.calibration.drift}};
  j["overrides"] = ordered_json::object();
  for (const auto& [node, list] : c.overrides) j["overrides"][node] = list;
  if (!c.schedule.empty()) {  // only then: the studies before schedules keep their identity
    j["schedule"] = ordered_json::array();
    for (const auto& w : c.schedule)
      j["schedule"].push_back({{"time", w.time}, {"strategy", controller::to_string(w.strategy)}});
  }
  if (c.position_fixes.period > 0)  // only then, as the schedule
    j["position_fixes"] = {{"period", c.position_fixes.period}, {"sigma", c.position_fixes.sigma}};
  return j.dump(2);
}

void claim_study_folder(const std::string& dir, const std::string& identity) {
  const fs::path file = fs::path(dir) / "study.json";
  fs::create_directories(fs::path(dir) / "records");
  if (!fs::exists(file)) {
    std::ofstream(file) << identity << "\n";
    return;
  }
  ordered_json there;
  try {
    there = ordered_json::parse(read_text(file));
  } catch (const std::exception& e) {
    throw StudyFolderError(file.string() + ": not a study file (" + e.what() + ")");
  }
  const ordered_json here = ordered_json::parse(identity);
  const std::string d = first_difference(here, there);
  if (!d.empty())
    throw StudyFolderError(file.string() + ": another study (key " + d + ": this run has " +
                           here.value(ordered_json::json_pointer(d), ordered_json()).dump() + ", the folder " +
                           there.value(ordered_json::json_pointer(d), ordered_json()).dump() + ")");
}

void save_trial_record(const std::string& dir, const TrialResult& result) {
  const fs::path records = fs::path(dir) / "records";
  fs::create_directories(records);
  const fs::path file = records / (std::to_string(result.spec.index) + ".txt");
  const fs::path part =
      records / ("." + std::to_string(result.spec.index) + "." + std::to_string(::getpid()) + ".part");
  {
    std::ofstream out(part);
    out << encode_trial_record(result);
    out.flush();
    if (!out) throw StudyFolderError("cannot write " + part.string());
  }
  fs::rename(part, file);  // atomic within the folder: a reader sees the whole record or none
}

std::map<int, TrialResult> load_trial_records(const std::string& dir) {
  std::map<int, TrialResult> out;
  const fs::path records = fs::path(dir) / "records";
  if (!fs::exists(records)) return out;
  for (const auto& e : fs::directory_iterator(records)) {
    if (e.path().extension() != ".txt" || e.path().filename().string()[0] == '.') continue;
    std::ifstream in(e.path());
    std::string first;
    TrialResult r;
    if (!std::getline(in, first) || !decode_trial_record(first, in, r) ||
        e.path().stem().string() != std::to_string(r.spec.index))
      throw StudyFolderError(e.path().string() + ": not a complete trial record");
    out[r.spec.index] = std::move(r);
  }
  return out;
}

std::vector<TrialResult> merge_trial_records(const std::vector<std::string>& dirs, const ExperimentConfig& config,
                                             const std::vector<TrialSpec>& plan) {
  std::map<int, TrialResult> all;
  std::map<int, std::string> from;
  std::string identity;
  for (const auto& dir : dirs) {
    const std::string mine = read_text(fs::path(dir) / "study.json");
    if (mine.empty()) throw StudyFolderError(dir + ": no study.json (not a snake_experiment folder)");
    if (identity.empty()) identity = mine;
    const std::string d = first_difference(ordered_json::parse(identity), ordered_json::parse(mine));
    if (!d.empty())
      throw StudyFolderError(dir + ": another study than " + dirs.front() + " (study.json key " + d + ")");
    for (auto& [index, r] : load_trial_records(dir)) {
      if (all.count(index)) {
        if (encode_trial_record(all[index]) != encode_trial_record(r))
          throw StudyFolderError("trial " + std::to_string(index) + " differs between " + from[index] + " and " + dir);
        continue;
      }
      from[index] = dir;
      all[index] = std::move(r);
    }
  }
  std::vector<TrialResult> results;
  std::vector<int> missing;
  for (const auto& spec : plan) {
    auto it = all.find(spec.index);
    if (it == all.end()) {
      missing.push_back(spec.index);
      continue;
    }
    TrialResult r = std::move(it->second);
    r.spec = spec;
    r.metrics = trial_metrics(r.trajectory, config.jam, config.duration);
    results.push_back(std::move(r));
  }
  if (!missing.empty()) {
    std::string list;
    for (std::size_t k = 0; k < missing.size() && k < 10; ++k) list += (k ? ", " : "") + std::to_string(missing[k]);
    if (missing.size() > 10) list += ", ...";
    throw StudyFolderError(std::to_string(missing.size()) + " of " + std::to_string(plan.size()) +
                           " trials have no record in these folders (" + list + "): run them with --resume");
  }
  return results;
}

}  // namespace snake_dc::experiment
