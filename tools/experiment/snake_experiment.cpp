// snake_experiment: the paper's comparison (Fig. 6) from an experiment file.
//   snake_experiment EXPERIMENT.yaml [--jobs N] [--output DIR | --dir DIR | --resume DIR]
//                    [--shard K/N] [--duration S] [--poses N] [--trials N] [--strategies nc,ds,...]
//                    [--pose-seed N] [--trial-seed N] [--dds] [--only INDEX] [--no-plots]
//                    [--calibrate-on WORLD | --no-calibration] [--calibrate-only]
//                    [-p NODE:key:=value]...   (--help lists them)
//   snake_experiment merge DIR... [--output DIR | --dir DIR] [--no-plots]
// Runs strategies x poses x trials, each config.duration s of sim time, in-process in N worker
// processes (default: one per core), or with --dds one after another through snake_launch (the
// full component stack over Fast DDS). Writes runs/experiments/<stamp>-<name>/ (or --dir DIR)
// with study.json, records/ (one exact record per finished trial, kept as it ends), trials.csv,
// trajectories/, summary.json, fig6.png and timing.csv/json (the wall times: the rest is the
// same bits wherever the trials ran); prints a summary table. --resume DIR runs the trials DIR
// has no record of (after Ctrl-C, a killed worker or a cancelled array task) with the same command
// line; --shard K/N runs every N-th trial of the plan (a cluster array task: tools/slurm/), and
// `merge` builds the study from the shards' folders, equal to a one-machine run bit for bit.
// -p adds a parameter override for a node of the launch (after the experiment's own), e.g.
// -p controller:lateral.stiffness:=2.0; --pose-seed/--trial-seed draw other poses and
// perturbations (judge a change on fresh seeds). --calibrate-on WORLD runs the paper's friction
// calibration on that open ground before the trials (the experiment file's `calibration:` does
// the same); --no-calibration skips the file's; --calibrate-only writes friction_offsets.yaml and
// open_ground.csv and runs no trial (a calibration file for launches: config/calibration/).
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "snake_dc/control/directional_compliance.hpp"
#include "snake_dc/experiment/closed_loop_trial.hpp"
#include "snake_dc/experiment/experiment_report.hpp"
#include "snake_dc/experiment/study_folder.hpp"
#include "snake_dc/experiment/trial_metrics.hpp"
#include "snake_dc/experiment/worker_pool.hpp"
#include "snake_dc/runtime/child_process.hpp"
#include "snake_dc/runtime/command_line.hpp"
#include "snake_dc/runtime/config_files.hpp"

namespace fs = std::filesystem;
using namespace snake_dc;
using namespace snake_dc::experiment;

namespace {

[[noreturn]] void fail(const std::string& message) {
  std::cerr << "snake_experiment: " << message << std::endl;
  std::exit(2);
}

std::string format_duration(double s) {
  char text[32];
  if (s >= 60)
    std::snprintf(text, sizeof(text), "%dm%02ds", static_cast<int>(s) / 60, static_cast<int>(s) % 60);
  else
    std::snprintf(text, sizeof(text), "%.0fs", s);
  return text;
}

/// One status line: a bar on a terminal (redrawn), a line every 10% otherwise (logs, CI).
class Progress {
 public:
  Progress(std::size_t trials, double total_sim) : trials_(trials), total_(total_sim), tty_(isatty(2) != 0) {}
  /// Trials finished before this run (--resume): counted as done, not in the rate.
  void already_done(std::size_t trials, double sim) {
    done_ += trials;
    sim_before_ = sim;
  }
  void add_sim(double seconds) { sim_.fetch_add(static_cast<long long>(seconds * 1000.0)); }
  void trial_done() { ++done_; }
  void print(bool final = false) {
    const double ran = static_cast<double>(sim_.load()) / 1000.0, sim = sim_before_ + ran;
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
    const double fraction = total_ > 0 ? std::min(1.0, sim / total_) : 1.0;
    const double left = total_ - sim;
    const int decile = static_cast<int>(fraction * 10);
    if (!tty_ && !final && decile <= last_decile_) return;
    last_decile_ = decile;
    std::string bar(30, '.');
    for (int i = 0; i < static_cast<int>(fraction * 30); ++i) bar[static_cast<std::size_t>(i)] = '#';
    const double eta = ran > 0 ? wall * left / ran : 0;
    std::fprintf(stderr, "%s[%s] %3.0f%%  %zu/%zu trials  sim %.0f s  RTF %.1f  elapsed %s  ETA %s%s", tty_ ? "\r" : "",
                 bar.c_str(), 100 * fraction, done_.load(), trials_, sim, wall > 0 ? ran / wall : 0.0,
                 format_duration(wall).c_str(), format_duration(eta).c_str(), tty_ && !final ? "   " : "\n");
    std::fflush(stderr);
  }

 private:
  std::size_t trials_;
  double total_;
  bool tty_;
  std::atomic<long long> sim_{0};
  std::atomic<std::size_t> done_{0};
  double sim_before_ = 0;
  int last_decile_ = -1;
  std::chrono::steady_clock::time_point t0_ = std::chrono::steady_clock::now();
};

/// What defines a study on the command line. study.json keeps them as arguments, so `merge` and
/// `--resume` rebuild exactly the same plan.
struct StudyOptions {
  std::string file;
  double duration = -1;
  int poses = -1, trials = -1;
  std::string strategies;
  std::vector<std::string> overrides;
  long long pose_seed = -1, trial_seed = -1;
  bool dds = false, no_calibration = false;
  std::string calibrate_on;
};

void add_study_options(CLI::App& app, StudyOptions& o) {
  app.add_option("experiment_file", o.file,
                 "Experiment file (a path, or one under config/: experiments/peg_array.yaml)")
      ->required();
  app.add_option("--duration", o.duration, "Seconds of sim time per trial (default: the file's)")
      ->check(CLI::PositiveNumber);
  app.add_option("--poses", o.poses, "Initial poses (default: the file's)")->check(CLI::PositiveNumber);
  app.add_option("--trials", o.trials, "Trials per pose (default: the file's)")->check(CLI::PositiveNumber);
  app.add_option("--strategies", o.strategies, "Comma-separated strategies: " + std::string(control::strategy_names()));
  app.add_option("--pose-seed", o.pose_seed, "Seed of the initial poses (default: the file's)")
      ->check(CLI::PositiveNumber);
  app.add_option("--trial-seed", o.trial_seed, "Seed of the perturbations (default: the file's)")
      ->check(CLI::PositiveNumber);
  app.add_flag("--dds", o.dds, "Run each trial through snake_launch (the components over Fast DDS)");
  app.add_option("--calibrate-on", o.calibrate_on, "Open-ground world for the friction calibration before the trials");
  app.add_flag("--no-calibration", o.no_calibration, "Skip the experiment file's calibration");
  app.add_option("-p,--param", o.overrides, "Parameter override NODE:key:=value for a node of the launch (repeatable)")
      ->allow_extra_args(false);
}

/// The options as a command line (the experiment file absolute), for study.json.
std::vector<std::string> study_arguments(const StudyOptions& o) {
  auto number = [](double x) {
    char text[40];
    std::snprintf(text, sizeof(text), "%.17g", x);
    return std::string(text);
  };
  std::vector<std::string> a = {fs::absolute(runtime::find_config_file(o.file)).lexically_normal().string()};
  if (o.duration > 0) a.insert(a.end(), {"--duration", number(o.duration)});
  if (o.poses > 0) a.insert(a.end(), {"--poses", std::to_string(o.poses)});
  if (o.trials > 0) a.insert(a.end(), {"--trials", std::to_string(o.trials)});
  if (!o.strategies.empty()) a.insert(a.end(), {"--strategies", o.strategies});
  if (o.pose_seed > 0) a.insert(a.end(), {"--pose-seed", std::to_string(o.pose_seed)});
  if (o.trial_seed > 0) a.insert(a.end(), {"--trial-seed", std::to_string(o.trial_seed)});
  if (o.dds) a.push_back("--dds");
  if (!o.calibrate_on.empty()) a.insert(a.end(), {"--calibrate-on", o.calibrate_on});
  if (o.no_calibration) a.push_back("--no-calibration");
  for (const auto& p : o.overrides) a.insert(a.end(), {"-p", p});
  return a;
}

/// The experiment file with the options applied (exits 2 with the reason when they do not fit).
ExperimentConfig resolve_study(const StudyOptions& o) {
  const std::string path = runtime::find_config_file(o.file);
  if (path.empty()) fail("no such experiment file '" + o.file + "'");
  ExperimentConfig config;
  try {
    config = load_experiment_config(path);
  } catch (const std::exception& e) {
    fail(e.what());
  }
  for (const auto& p : o.overrides) {
    const auto split = launch::split_node_override(p);
    if (!split) fail("-p: expected NODE:key:=value, got '" + p + "'");
    const auto& [node, setting] = *split;
    if (!config.launch.node_named(node)) fail("-p: no node '" + node + "' in " + config.launch_file);
    config.overrides[node].push_back(setting);
  }
  if (!o.calibrate_on.empty() && o.no_calibration) fail("--calibrate-on and --no-calibration exclude each other");
  if (!o.calibrate_on.empty()) {
    if (runtime::find_config_file(o.calibrate_on).empty())
      fail("--calibrate-on: no such world file '" + o.calibrate_on + "'");
    config.calibration.enabled = true;
    config.calibration.world = o.calibrate_on;
  }
  if (o.no_calibration) config.calibration.enabled = false;
  if (o.pose_seed > 0) config.pose_seed = static_cast<std::uint64_t>(o.pose_seed);
  if (o.trial_seed > 0) config.trial_seed = static_cast<std::uint64_t>(o.trial_seed);
  if (o.duration > 0) config.duration = o.duration;
  if (o.poses > 0) config.poses = o.poses;
  if (o.trials > 0) config.trials = o.trials;
  if (!o.strategies.empty()) {
    config.strategies.clear();
    std::stringstream list(o.strategies);
    for (std::string s; std::getline(list, s, ',');) {
      const auto strategy = control::strategy_from_string(s);
      if (!strategy) fail("--strategies: expected " + std::string(control::strategy_names()) + ", got '" + s + "'");
      config.strategies.push_back(*strategy);
    }
  }
  return config;
}

/// study.json: the study's identity and the arguments that rebuild it.
std::string study_file_text(const ExperimentConfig& config, const StudyOptions& o) {
  nlohmann::ordered_json j;
  j["study"] = nlohmann::ordered_json::parse(study_identity(config, o.dds));
  j["arguments"] = study_arguments(o);
  return j.dump(2);
}

/// A new folder runs/experiments/<stamp>-<name>[-dds][-k] under `parent`.
fs::path stamped_folder(const std::string& parent, const std::string& name) {
  char stamp[32];
  const std::time_t now = std::time(nullptr);
  std::strftime(stamp, sizeof(stamp), "%Y%m%d-%H%M%S", std::localtime(&now));
  fs::path dir = fs::path(parent) / (std::string(stamp) + "-" + name);
  for (int k = 1; fs::exists(dir); ++k)
    dir = fs::path(parent) / (std::string(stamp) + "-" + name + "-" + std::to_string(k));
  return dir;
}

/// The open-ground calibration before the trials (one per resting mode in the plan); the trials
/// of each strategy then load its offsets.
void calibrate(ExperimentConfig& config, const fs::path& dir) {
  // The paper's protocol: calibrate on open ground first; every trial then loads the offsets.
  // One calibration per resting mode in the plan (NC for nc and ds, PDC for pdc and ds_pdc, NDC
  // for ndc): the offset is what that mode shows on open ground.
  std::map<control::ComplianceMode, std::vector<control::Strategy>> by_rest;
  for (const auto s : config.strategies) by_rest[control::initial_mode(s)].push_back(s);
  std::ofstream drift(dir / "open_ground.csv");
  drift << "resting_mode,plane,region,peak_abs_absition\n";
  for (const auto& [rest, resting] : by_rest) {
    const std::string mode_name = control::to_string(rest).data();
    std::string lower = mode_name;
    for (auto& ch : lower) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    const std::string offsets_file = fs::absolute(dir / ("friction_offsets_" + lower + ".yaml")).string();
    try {
      const CalibrationRun cal = run_open_ground_calibration(config, offsets_file, resting.front());
      for (const auto s : resting) use_calibration_file(config, s, offsets_file);
      for (int p = 0; p < 2; ++p) {
        const char* plane = p == 0 ? "lateral" : "dorsal";
        drift << mode_name << "," << plane << ",window," << cal.run.absition_peak[p] << "\n";
        for (std::size_t r = 0; r < cal.region_drift[p].size(); ++r)
          drift << mode_name << "," << plane << "," << r << "," << cal.region_drift[p][r] << "\n";
      }
      std::printf(
          "snake_experiment: open-ground calibration (%s) on %s: lateral offset %.4f rad; drift over %.0f s: peak "
          "|absition| %.3f rad·s (lateral), %.3f (dorsal); %.2f cm/s -> %s\n",
          mode_name.c_str(), config.calibration.world.c_str(), cal.run.lateral_offset, config.calibration.drift,
          cal.run.absition_peak[0], cal.run.absition_peak[1], 100.0 * cal.run.metrics.mean_velocity,
          offsets_file.c_str());
    } catch (const std::exception& e) {
      fail(e.what());
    }
  }
}

/// trials.csv, summary.json, the table, fig6.png. Returns how many trials failed.
int report(const fs::path& dir, const ExperimentConfig& config, const std::vector<TrialResult>& results, bool plots) {
  write_report(dir.string(), config, results);
  std::cout << summary_table(summarize(config, results));
  int failed = 0;
  for (const auto& r : results)
    if (!r.error.empty()) {
      ++failed;
      std::cerr << "snake_experiment: trial " << trial_label(r.spec) << " failed: " << r.error << std::endl;
    }
  if (plots) {
    const std::string script = runtime::find_config_file("../tools/plot_experiment.py");
    if (!script.empty()) {
      const pid_t pid = runtime::spawn_process({"/usr/bin/python3", script, dir.string()}, (dir / "plot.log").string());
      if (pid < 0 || runtime::wait_process(pid) != 0)
        std::cerr << "snake_experiment: plotting failed (see " << (dir / "plot.log").string() << ")" << std::endl;
    } else {
      std::cerr << "snake_experiment: plot_experiment.py not found; skipping the figure" << std::endl;
    }
  }
  return failed;
}

/// snake_experiment merge DIR...: the study of the shards' folders.
int merge_main(int argc, char** argv) {
  std::vector<std::string> dirs;
  std::string output = "runs/experiments", exact;
  bool plots = true;
  CLI::App app(
      "Builds one study (trials.csv, summary.json, fig6.png, records/) from the folders of its shards "
      "(snake_experiment --shard K/N), equal to a one-machine run of the same study.",
      "snake_experiment merge");
  app.add_option("folders", dirs, "The shards' experiment folders")->required()->check(CLI::ExistingDirectory);
  app.add_option("--output", output, "Folder for the merged experiment folder")->capture_default_str();
  app.add_option("--dir", exact, "The merged experiment folder itself (instead of a new one under --output)");
  app.add_flag("!--no-plots", plots, "Skip fig6.png");
  if (auto code = runtime::parse_command_line(app, argc, argv)) return *code;
  const auto t0 = std::chrono::steady_clock::now();
  nlohmann::ordered_json study;
  try {
    std::ifstream in(fs::path(dirs.front()) / "study.json");
    study = nlohmann::ordered_json::parse(in);
  } catch (const std::exception& e) {
    fail(dirs.front() + "/study.json: not a study file (" + e.what() + ")");
  }
  // The shards' own command line, parsed as the run parsed it.
  StudyOptions o;
  CLI::App again("", "snake_experiment");
  add_study_options(again, o);
  std::vector<std::string> args = study.value("arguments", std::vector<std::string>{});
  std::reverse(args.begin(), args.end());
  try {
    again.parse(args);
  } catch (const CLI::ParseError& e) {
    fail(dirs.front() + "/study.json: arguments do not parse (" + e.what() + ")");
  }
  ExperimentConfig config = resolve_study(o);
  const fs::path dir = exact.empty() ? stamped_folder(output, config.name + "-merged") : fs::path(exact);
  std::vector<TrialResult> results;
  try {
    results = merge_trial_records(dirs, config, trial_plan(config));
    claim_study_folder(dir.string(), study_file_text(config, o));
    for (const auto& r : results) save_trial_record(dir.string(), r);
  } catch (const std::exception& e) {
    fail(e.what());
  }
  for (const auto& e : fs::directory_iterator(dirs.front())) {  // the calibration, as each shard made it
    const std::string name = e.path().filename().string();
    if (name == "open_ground.csv" || name.rfind("friction_offsets_", 0) == 0)
      fs::copy_file(e.path(), dir / name, fs::copy_options::overwrite_existing);
  }
  std::printf("snake_experiment: merged %zu trials from %zu folders -> %s\n", results.size(), dirs.size(), dir.c_str());
  const int failed = report(dir, config, results, plots);
  write_timing(dir.string(), results, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 0);
  return failed ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::string(argv[1]) == "merge") return merge_main(argc - 1, argv + 1);
  StudyOptions o;
  std::string output = "runs/experiments", exact, resume, shard_text;
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  int only = -1, video = -1;
  bool plots = true, calibrate_only = false;
  CLI::App app(
      "The paper's comparison (Fig. 6): strategies x poses x trials of the experiment file, "
      "in-process in worker processes (or --dds through snake_launch), with a summary table. "
      "'snake_experiment merge DIR...' builds a study from its shards.",
      "snake_experiment");
  add_study_options(app, o);
  app.add_option("--jobs", jobs, "Worker processes (default: one per core)")->check(CLI::PositiveNumber);
  auto* out_opt = app.add_option("--output", output, "Folder for the experiment folder")->capture_default_str();
  auto* dir_opt = app.add_option("--dir", exact, "The experiment folder itself (instead of a new one under --output)");
  app.add_option("--resume", resume, "Go on with the study in this folder: run the trials it has no record of")
      ->check(CLI::ExistingDirectory)
      ->excludes(out_opt)
      ->excludes(dir_opt);
  app.add_option("--shard", shard_text, "Run slice K of N of the plan (every N-th trial from the K-th)");
  app.add_option("--only", only, "Run only trial INDEX of the plan")->check(CLI::NonNegativeNumber);
  app.add_option("--video", video, "Run only trial INDEX, through snake_launch, and keep its run.mp4 and run.mcap")
      ->check(CLI::NonNegativeNumber);
  app.add_flag("!--no-plots", plots, "Skip fig6.png");
  app.add_flag("--calibrate-only", calibrate_only, "Write friction_offsets_<mode>.yaml and run no trial");
  if (auto code = runtime::parse_command_line(app, argc, argv)) return *code;
  if (video >= 0) {  // the same trajectory as in-process (tests/experiment), watched
    if (only >= 0 && only != video) fail("--video and --only name different trials");
    only = video;
    o.dds = true;
  }
  ExperimentConfig config = resolve_study(o);
  if (calibrate_only && !config.calibration.enabled)
    fail("--calibrate-only: the experiment has no 'calibration:' (or give --calibrate-on WORLD)");
  std::vector<TrialSpec> plan = trial_plan(config);
  if (!shard_text.empty()) {
    if (only >= 0) fail("--shard and --only exclude each other");
    try {
      plan = shard_of(plan, parse_shard(shard_text));
    } catch (const std::exception& e) {
      fail(e.what());
    }
  }
  if (only >= 0) {
    if (only >= static_cast<int>(plan.size())) fail("--only: the plan has " + std::to_string(plan.size()) + " trials");
    plan = {plan[static_cast<std::size_t>(only)]};
  }
  if (o.dds) jobs = 1;  // each DDS trial is three processes already

  fs::path dir = !resume.empty()  ? fs::path(resume)
                 : !exact.empty() ? fs::path(exact)
                                  : stamped_folder(output, config.name + (o.dds ? "-dds" : ""));
  if (!resume.empty() && !fs::exists(dir / "study.json"))
    fail("--resume: " + resume + " has no study.json (not a snake_experiment folder)");
  std::map<int, TrialResult> done;
  try {
    claim_study_folder(dir.string(), study_file_text(config, o));
    done = load_trial_records(dir.string());
  } catch (const std::exception& e) {
    fail(e.what());
  }
  std::vector<TrialSpec> todo;
  for (const auto& t : plan)
    if (!done.count(t.index)) todo.push_back(t);
  jobs = std::max(1, std::min<int>(jobs, static_cast<int>(todo.size())));
  std::printf(
      "snake_experiment: %s: %zu trials of %.0f s (%zu strategies x %d poses x %d trials%s), %s, %d job%s -> %s\n",
      config.name.c_str(), plan.size(), config.duration, config.strategies.size(), config.poses, config.trials,
      shard_text.empty() ? "" : (", shard " + shard_text).c_str(), o.dds ? "through DDS (snake_launch)" : "in-process",
      jobs, jobs == 1 ? "" : "s", dir.string().c_str());
  if (plan.size() != todo.size())
    std::printf("snake_experiment: resuming: %zu of them already in %s, %zu to run\n", plan.size() - todo.size(),
                (dir / "records").c_str(), todo.size());
  std::fflush(stdout);

  if (config.calibration.enabled) {
    calibrate(config, dir);
    if (calibrate_only) return 0;
  }

  const auto t0 = std::chrono::steady_clock::now();
  Progress progress(plan.size(), config.duration * static_cast<double>(plan.size()));
  progress.already_done(plan.size() - todo.size(), config.duration * static_cast<double>(plan.size() - todo.size()));
  auto keep = [&](const TrialResult& r) {  // as soon as a trial ends: an interrupted study keeps it
    save_trial_record(dir.string(), r);
    progress.trial_done();
  };
  std::vector<TrialResult> ran;
  const std::string launcher = (fs::path(runtime::executable_dir()) / "snake_launch").string();
  if (o.dds && !fs::exists(launcher)) fail("--dds: snake_launch not found next to snake_experiment (" + launcher + ")");
  std::atomic<bool> finished{false};
  std::thread printer;
  auto start_printer = [&] {
    printer = std::thread([&] {
      while (!finished) {
        progress.print();
        std::this_thread::sleep_for(std::chrono::milliseconds(500));
      }
    });
  };
  try {
    if (o.dds) {
      start_printer();
      for (const auto& t : todo) {
        const fs::path trial_dir = dir / "dds" / trial_label(t);
        TrialResult r = run_trial_through_dds(config, t, launcher, trial_dir.string(),
                                              "/snake_experiment_" + std::to_string(::getpid()), video >= 0);
        if (video >= 0)
          for (const auto& run : fs::directory_iterator(trial_dir))
            if (fs::exists(run.path() / "run.mp4"))
              std::printf("snake_experiment: video %s\n", (run.path() / "run.mp4").c_str());
        progress.add_sim(config.duration);
        keep(r);
        ran.push_back(std::move(r));
      }
    } else if (!todo.empty()) {
      ran = run_trials_in_workers(config, todo, jobs, {start_printer, [&](double t) { progress.add_sim(t); }, keep});
    }
  } catch (const std::exception& e) {
    fail(e.what());
  }
  finished = true;
  if (printer.joinable()) printer.join();
  progress.print(true);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  std::vector<TrialResult> results;  // the plan's, in plan order: earlier records and this run's
  for (const auto& t : plan) {
    auto it = done.find(t.index);
    if (it != done.end()) {
      TrialResult r = it->second;
      r.spec = t;
      r.metrics = trial_metrics(r.trajectory, config.jam, config.duration);
      results.push_back(std::move(r));
    } else {
      results.push_back(
          *std::find_if(ran.begin(), ran.end(), [&](const TrialResult& r) { return r.spec.index == t.index; }));
    }
  }
  const int failed = report(dir, config, results, plots && shard_text.empty());
  write_timing(dir.string(), results, wall, jobs);
  std::printf("snake_experiment: %zu trials in %s wall (%.0f s of sim time, %d job%s); results in %s\n", todo.size(),
              format_duration(wall).c_str(), config.duration * static_cast<double>(todo.size()), jobs,
              jobs == 1 ? "" : "s", fs::absolute(dir).string().c_str());
  return failed ? 1 : 0;
}
