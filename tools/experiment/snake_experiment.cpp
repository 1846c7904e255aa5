// snake_experiment: the paper's comparison (Fig. 6) from an experiment file.
//   snake_experiment EXPERIMENT.yaml [--jobs N] [--output DIR] [--duration S] [--poses N]
//                    [--trials N] [--strategies nc,ds,...] [--pose-seed N] [--trial-seed N]
//                    [--dds] [--only INDEX] [--no-plots] [--calibrate-on WORLD | --no-calibration]
//                    [--calibrate-only] [-p NODE:key:=value]...   (--help lists them)
// Runs strategies x poses x trials, each config.duration s of sim time, in-process in N worker
// processes (default: one per core), or with --dds one after another through snake_launch (the
// full component stack over Fast DDS). Writes runs/experiments/<stamp>-<name>/ with trials.csv,
// trajectories/, summary.json and fig6.png; prints a summary table. -p adds a parameter override
// for a node of the launch (after the experiment's own), e.g. -p controller:lateral.stiffness:=2.0;
// --pose-seed/--trial-seed draw other poses and perturbations (judge a change on fresh seeds).
// --calibrate-on WORLD runs the paper's friction calibration on that open ground before the
// trials (the experiment file's `calibration:` does the same); --no-calibration skips the file's;
// --calibrate-only writes friction_offsets.yaml and open_ground.csv and runs no trial (a
// calibration file for launches: config/calibration/).
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <thread>

#include "snake_dc/control/directional_compliance.hpp"
#include "snake_dc/experiment/closed_loop_trial.hpp"
#include "snake_dc/experiment/experiment_report.hpp"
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
  if (s >= 60) std::snprintf(text, sizeof(text), "%dm%02ds", static_cast<int>(s) / 60, static_cast<int>(s) % 60);
  else std::snprintf(text, sizeof(text), "%.0fs", s);
  return text;
}

/// One status line: a bar on a terminal (redrawn), a line every 10% otherwise (logs, CI).
class Progress {
 public:
  Progress(std::size_t trials, double total_sim) : trials_(trials), total_(total_sim), tty_(isatty(2) != 0) {}
  void add_sim(double seconds) { sim_.fetch_add(static_cast<long long>(seconds * 1000.0)); }
  void trial_done() { ++done_; }
  void print(bool final = false) {
    const double sim = static_cast<double>(sim_.load()) / 1000.0;
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
    const double fraction = total_ > 0 ? std::min(1.0, sim / total_) : 1.0;
    const int decile = static_cast<int>(fraction * 10);
    if (!tty_ && !final && decile <= last_decile_) return;
    last_decile_ = decile;
    std::string bar(30, '.');
    for (int i = 0; i < static_cast<int>(fraction * 30); ++i) bar[static_cast<std::size_t>(i)] = '#';
    const double eta = fraction > 0 ? wall * (1 - fraction) / fraction : 0;
    std::fprintf(stderr, "%s[%s] %3.0f%%  %zu/%zu trials  sim %.0f s  RTF %.1f  elapsed %s  ETA %s%s",
                 tty_ ? "\r" : "", bar.c_str(), 100 * fraction, done_.load(), trials_, sim,
                 wall > 0 ? sim / wall : 0.0, format_duration(wall).c_str(), format_duration(eta).c_str(),
                 tty_ && !final ? "   " : "\n");
    std::fflush(stderr);
  }

 private:
  std::size_t trials_;
  double total_;
  bool tty_;
  std::atomic<long long> sim_{0};
  std::atomic<std::size_t> done_{0};
  int last_decile_ = -1;
  std::chrono::steady_clock::time_point t0_ = std::chrono::steady_clock::now();
};

}  // namespace

int main(int argc, char** argv) {
  std::string file, output = "runs/experiments";
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  double duration = -1;
  int poses = -1, trials = -1, only = -1, video = -1;
  std::string strategies;
  std::vector<std::string> overrides;
  long long pose_seed = -1, trial_seed = -1;
  bool dds = false, plots = true, no_calibration = false, calibrate_only = false;
  std::string calibrate_on;
  CLI::App app("The paper's comparison (Fig. 6): strategies x poses x trials of the experiment file, "
               "in-process in worker processes (or --dds through snake_launch), with a summary table.",
               "snake_experiment");
  app.add_option("experiment_file", file, "Experiment file (a path, or one under config/: experiments/peg_array.yaml)")
      ->required();
  app.add_option("--jobs", jobs, "Worker processes (default: one per core)")->check(CLI::PositiveNumber);
  app.add_option("--output", output, "Folder for the experiment folder")->capture_default_str();
  app.add_option("--duration", duration, "Seconds of sim time per trial (default: the file's)")->check(CLI::PositiveNumber);
  app.add_option("--poses", poses, "Initial poses (default: the file's)")->check(CLI::PositiveNumber);
  app.add_option("--trials", trials, "Trials per pose (default: the file's)")->check(CLI::PositiveNumber);
  app.add_option("--strategies", strategies, "Comma-separated strategies: " + std::string(control::strategy_names()));
  app.add_option("--pose-seed", pose_seed, "Seed of the initial poses (default: the file's)")->check(CLI::PositiveNumber);
  app.add_option("--trial-seed", trial_seed, "Seed of the perturbations (default: the file's)")->check(CLI::PositiveNumber);
  app.add_option("--only", only, "Run only trial INDEX of the plan")->check(CLI::NonNegativeNumber);
  app.add_flag("--dds", dds, "Run each trial through snake_launch (the components over Fast DDS)");
  app.add_option("--video", video, "Run only trial INDEX, through snake_launch, and keep its run.mp4 and run.mcap")
      ->check(CLI::NonNegativeNumber);
  app.add_flag("!--no-plots", plots, "Skip fig6.png");
  app.add_option("--calibrate-on", calibrate_on, "Open-ground world for the friction calibration before the trials");
  app.add_flag("--no-calibration", no_calibration, "Skip the experiment file's calibration");
  app.add_flag("--calibrate-only", calibrate_only, "Write friction_offsets_<mode>.yaml and run no trial");
  app.add_option("-p,--param", overrides, "Parameter override NODE:key:=value for a node of the launch (repeatable)")
      ->allow_extra_args(false);
  if (auto code = runtime::parse_command_line(app, argc, argv)) return *code;
  const std::string path = runtime::find_config_file(file);
  if (path.empty()) fail("no such experiment file '" + file + "'");
  ExperimentConfig config;
  try {
    config = load_experiment_config(path);
  } catch (const std::exception& e) {
    fail(e.what());
  }
  for (const auto& o : overrides) {
    const auto split = launch::split_node_override(o);
    if (!split) fail("-p: expected NODE:key:=value, got '" + o + "'");
    const auto& [node, setting] = *split;
    if (!config.launch.node_named(node)) fail("-p: no node '" + node + "' in " + config.launch_file);
    config.overrides[node].push_back(setting);
  }
  if (!calibrate_on.empty() && no_calibration) fail("--calibrate-on and --no-calibration exclude each other");
  if (!calibrate_on.empty()) {
    if (runtime::find_config_file(calibrate_on).empty()) fail("--calibrate-on: no such world file '" + calibrate_on + "'");
    config.calibration.enabled = true;
    config.calibration.world = calibrate_on;
  }
  if (no_calibration) config.calibration.enabled = false;
  if (calibrate_only && !config.calibration.enabled)
    fail("--calibrate-only: the experiment has no 'calibration:' (or give --calibrate-on WORLD)");
  if (pose_seed > 0) config.pose_seed = static_cast<std::uint64_t>(pose_seed);
  if (trial_seed > 0) config.trial_seed = static_cast<std::uint64_t>(trial_seed);
  if (duration > 0) config.duration = duration;
  if (poses > 0) config.poses = poses;
  if (trials > 0) config.trials = trials;
  if (!strategies.empty()) {
    config.strategies.clear();
    std::stringstream list(strategies);
    for (std::string s; std::getline(list, s, ',');) {
      const auto strategy = control::strategy_from_string(s);
      if (!strategy) fail("--strategies: expected " + std::string(control::strategy_names()) + ", got '" + s + "'");
      config.strategies.push_back(*strategy);
    }
  }
  std::vector<TrialSpec> plan = trial_plan(config);
  if (video >= 0) {  // the same trajectory as in-process (tests/experiment), watched
    if (only >= 0 && only != video) fail("--video and --only name different trials");
    only = video;
    dds = true;
  }
  if (only >= 0) {
    if (only >= static_cast<int>(plan.size())) fail("--only: the plan has " + std::to_string(plan.size()) + " trials");
    plan = {plan[static_cast<std::size_t>(only)]};
  }
  if (dds) jobs = 1;  // each DDS trial is three processes already
  jobs = std::min<int>(jobs, static_cast<int>(plan.size()));

  char stamp[32];
  const std::time_t now = std::time(nullptr);
  std::strftime(stamp, sizeof(stamp), "%Y%m%d-%H%M%S", std::localtime(&now));
  fs::path dir = fs::path(output) / (std::string(stamp) + "-" + config.name + (dds ? "-dds" : ""));
  for (int k = 1; fs::exists(dir); ++k) dir = fs::path(output) / (std::string(stamp) + "-" + config.name + "-" + std::to_string(k));
  fs::create_directories(dir);
  std::printf("snake_experiment: %s: %zu trials of %.0f s (%zu strategies x %d poses x %d trials), %s, %d job%s -> %s\n",
              config.name.c_str(), plan.size(), config.duration, config.strategies.size(), config.poses, config.trials,
              dds ? "through DDS (snake_launch)" : "in-process", jobs, jobs == 1 ? "" : "s", dir.string().c_str());
  std::fflush(stdout);

  if (config.calibration.enabled) {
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
        std::printf("snake_experiment: open-ground calibration (%s) on %s: lateral offset %.4f rad; drift over %.0f s: peak |absition| %.3f rad·s (lateral), %.3f (dorsal); %.2f cm/s -> %s\n",
                    mode_name.c_str(), config.calibration.world.c_str(), cal.run.lateral_offset, config.calibration.drift,
                    cal.run.absition_peak[0], cal.run.absition_peak[1], 100.0 * cal.run.metrics.mean_velocity, offsets_file.c_str());
      } catch (const std::exception& e) {
        fail(e.what());
      }
    }
    if (calibrate_only) return 0;
  }

  const auto t0 = std::chrono::steady_clock::now();
  std::vector<TrialResult> results(plan.size());
  Progress progress(plan.size(), config.duration * static_cast<double>(plan.size()));
  const std::string launcher = (fs::path(runtime::executable_dir()) / "snake_launch").string();
  if (dds && !fs::exists(launcher)) fail("--dds: snake_launch not found next to snake_experiment (" + launcher + ")");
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
  if (dds) {
    start_printer();
    for (std::size_t k = 0; k < plan.size(); ++k) {
      const fs::path trial_dir = dir / "dds" / trial_label(plan[k]);
      results[k] = run_trial_through_dds(config, plan[k], launcher, trial_dir.string(),
                                         "/snake_experiment_" + std::to_string(::getpid()), video >= 0);
      if (video >= 0)
        for (const auto& run : fs::directory_iterator(trial_dir))
          if (fs::exists(run.path() / "run.mp4")) std::printf("snake_experiment: video %s\n", (run.path() / "run.mp4").c_str());
      progress.add_sim(config.duration);
      progress.trial_done();
    }
  } else {
    try {
      results = run_trials_in_workers(config, plan, jobs,
                                      {start_printer, [&](double t) { progress.add_sim(t); },
                                       [&] { progress.trial_done(); }});
    } catch (const std::exception& e) {
      fail(e.what());
    }
  }
  finished = true;
  printer.join();
  progress.print(true);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  write_report(dir.string(), config, results, wall, jobs);
  const auto summaries = summarize(config, results);
  std::cout << summary_table(summaries);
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
  std::printf("snake_experiment: %zu trials in %s wall (%.0f s of sim time, %d job%s); results in %s\n", results.size(),
              format_duration(wall).c_str(), config.duration * static_cast<double>(results.size()), jobs,
              jobs == 1 ? "" : "s", fs::absolute(dir).string().c_str());
  return failed ? 1 : 0;
}
