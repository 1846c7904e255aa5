#include "snake_dc/experiment/study_run.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <thread>

#include "snake_dc/controller/directional_compliance.hpp"
#include "snake_dc/experiment/closed_loop_trial.hpp"
#include "snake_dc/experiment/experiment_report.hpp"
#include "snake_dc/experiment/study_folder.hpp"
#include "snake_dc/experiment/study_progress.hpp"
#include "snake_dc/experiment/trial_metrics.hpp"
#include "snake_dc/experiment/worker_pool.hpp"
#include "snake_dc/runtime/config_files.hpp"
#include "snake_dc/runtime/run_folder.hpp"

namespace snake_dc::experiment {

namespace fs = std::filesystem;

namespace {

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
    const std::string error = runtime::run_plot_script("plot_experiment.py", dir, dir / "plot.log");
    if (!error.empty()) std::cerr << "snake_experiment: " << error << "; no figure" << std::endl;
  }
  return failed;
}

}  // namespace

void add_study_run_options(CLI::App& app, StudyRunOptions& r) {
  add_study_options(app, r.study);
  app.add_option("--jobs", r.jobs, "Worker processes (default: one per core)")->check(CLI::PositiveNumber);
  auto* out_opt = app.add_option("--output", r.output, "Folder for the experiment folder")->capture_default_str();
  auto* dir_opt =
      app.add_option("--dir", r.exact, "The experiment folder itself (instead of a new one under --output)");
  app.add_option("--resume", r.resume, "Go on with the study in this folder: run the trials it has no record of")
      ->check(CLI::ExistingDirectory)
      ->excludes(out_opt)
      ->excludes(dir_opt);
  app.add_option("--shard", r.shard, "Run slice K of N of the plan (every N-th trial from the K-th)");
  app.add_option("--only", r.only, "Run only trial INDEX of the plan")->check(CLI::NonNegativeNumber);
  app.add_option("--video", r.video, "Run only trial INDEX, through snake_launch, and keep its run.mp4 and run.mcap")
      ->check(CLI::NonNegativeNumber);
  app.add_flag("!--no-plots", r.plots, "Skip fig6.png");
  app.add_flag("--calibrate-only", r.calibrate_only, "Write friction_offsets_<mode>.yaml and run no trial");
}

namespace {

/// The trials of this run: the experiment's plan, or the shard of it, or the one trial asked for.
std::vector<TrialSpec> study_plan(const ExperimentConfig& config, const std::string& shard_text, int only) {
  std::vector<TrialSpec> plan = trial_plan(config);
  if (!shard_text.empty()) {
    if (only >= 0) throw StudyError("--shard and --only exclude each other");
    try {
      plan = shard_of(plan, parse_shard(shard_text));
    } catch (const std::exception& e) {
      throw StudyError(e.what());
    }
  }
  if (only >= 0) {
    if (only >= static_cast<int>(plan.size()))
      throw StudyError("--only: the plan has " + std::to_string(plan.size()) + " trials");
    plan = {plan[static_cast<std::size_t>(only)]};
  }
  return plan;
}

/// Runs `todo` (of the `planned` trials), through snake_launch one by one or in `jobs` worker
/// processes, saving each record in `dir` as it ends and printing the progress.
std::vector<TrialResult> run_todo(const ExperimentConfig& config, const StudyOptions& o, const fs::path& dir,
                                  std::size_t planned, const std::vector<TrialSpec>& todo, int jobs, bool video) {
  StudyProgress progress(planned, config.duration * static_cast<double>(planned));
  progress.already_done(planned - todo.size(), config.duration * static_cast<double>(planned - todo.size()));
  auto keep = [&](const TrialResult& r) {  // as soon as a trial ends: an interrupted study keeps it
    save_trial_record(dir.string(), r);
    progress.trial_done();
  };
  std::vector<TrialResult> ran;
  const std::string launcher = (fs::path(runtime::executable_dir()) / "snake_launch").string();
  if (o.dds && !fs::exists(launcher))
    throw StudyError("--dds: snake_launch not found next to snake_experiment (" + launcher + ")");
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
                                              "/snake_experiment_" + std::to_string(::getpid()), video);
        if (video)
          for (const auto& run : fs::directory_iterator(trial_dir))
            if (fs::exists(run.path() / "run.mp4"))
              std::printf("snake_experiment: video %s\n", (run.path() / "run.mp4").c_str());
        progress.add_sim(config.duration);
        keep(r);
        ran.push_back(std::move(r));
      }
    } else if (!todo.empty()) {
      auto workers_started = [&](const std::vector<pid_t>& pids) {
        std::string list;  // so that one can watch (or stop) a worker from outside
        for (const pid_t pid : pids) list += (list.empty() ? "" : " ") + std::to_string(pid);
        std::printf("snake_experiment: worker processes: %s\n", list.c_str());
        std::fflush(stdout);
        start_printer();
      };
      ran = run_trials_in_workers(config, todo, jobs, {workers_started, [&](double t) { progress.add_sim(t); }, keep});
    }
  } catch (const std::exception& e) {
    throw StudyError(e.what());
  }
  finished = true;
  if (printer.joinable()) printer.join();
  progress.print(true);
  return ran;
}

/// The plan's results in plan order: the folder's earlier records (their metrics recomputed) and this run's.
std::vector<TrialResult> in_plan_order(const ExperimentConfig& config, const std::vector<TrialSpec>& plan,
                                       const std::map<int, TrialResult>& done, const std::vector<TrialResult>& ran) {
  std::vector<TrialResult> results;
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
  return results;
}

}  // namespace

void calibrate_study(ExperimentConfig& config, const fs::path& dir) {
  // The paper's protocol: calibrate on open ground first; every trial then loads the offsets.
  // One calibration per resting mode in the plan (NC for nc and ds, PDC for pdc and ds_pdc, NDC
  // for ndc): the offset is what that mode shows on open ground.
  std::map<controller::ComplianceMode, std::vector<controller::Strategy>> by_rest;
  for (const auto s : config.strategies) by_rest[controller::initial_mode(s)].push_back(s);
  std::ofstream drift(dir / "open_ground.csv");
  drift << "resting_mode,plane,region,peak_abs_absition\n";
  for (const auto& [rest, resting] : by_rest) {
    const std::string mode_name = controller::to_string(rest).data();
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
      throw StudyError(e.what());
    }
  }
}

int run_study(const StudyRunOptions& options) {
  StudyOptions o = options.study;
  int jobs = options.jobs, only = options.only;
  const int video = options.video;
  const bool plots = options.plots, calibrate_only = options.calibrate_only;
  const std::string &output = options.output, &exact = options.exact, &resume = options.resume,
                    &shard_text = options.shard;
  if (video >= 0) {  // the same trajectory as in-process (tests/experiment), watched
    if (only >= 0 && only != video) throw StudyError("--video and --only name different trials");
    only = video;
    o.dds = true;
  }
  ExperimentConfig config = resolve_study(o);
  if (calibrate_only && !config.calibration.enabled)
    throw StudyError("--calibrate-only: the experiment has no 'calibration:' (or give --calibrate-on WORLD)");
  const std::vector<TrialSpec> plan = study_plan(config, shard_text, only);
  if (o.dds) jobs = 1;  // each DDS trial is three processes already

  fs::path dir = !resume.empty()  ? fs::path(resume)
                 : !exact.empty() ? fs::path(exact)
                                  : runtime::stamped_folder(output, config.name + (o.dds ? "-dds" : ""));
  if (!resume.empty() && !fs::exists(dir / "study.json"))
    throw StudyError("--resume: " + resume + " has no study.json (not a snake_experiment folder)");
  std::map<int, TrialResult> done;
  try {
    claim_study_folder(dir.string(), study_file_text(config, o));
    done = load_trial_records(dir.string());
  } catch (const std::exception& e) {
    throw StudyError(e.what());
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
    calibrate_study(config, dir);
    if (calibrate_only) return 0;
  }

  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<TrialResult> ran = run_todo(config, o, dir, plan.size(), todo, jobs, video >= 0);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  const std::vector<TrialResult> results = in_plan_order(config, plan, done, ran);
  const int failed = report(dir, config, results, plots && shard_text.empty());
  write_timing(dir.string(), results, wall, jobs);
  std::printf("snake_experiment: %zu trials in %s wall (%.0f s of sim time, %d job%s); results in %s\n", todo.size(),
              format_duration(wall).c_str(), config.duration * static_cast<double>(todo.size()), jobs,
              jobs == 1 ? "" : "s", fs::absolute(dir).string().c_str());
  return failed ? 1 : 0;
}

void add_merge_options(CLI::App& app, MergeOptions& o) {
  app.add_option("folders", o.folders, "The shards' experiment folders")->required()->check(CLI::ExistingDirectory);
  app.add_option("--output", o.output, "Folder for the merged experiment folder")->capture_default_str();
  app.add_option("--dir", o.exact, "The merged experiment folder itself (instead of a new one under --output)");
  app.add_flag("!--no-plots", o.plots, "Skip fig6.png");
}

int merge_studies(const MergeOptions& m) {
  const std::vector<std::string>& dirs = m.folders;
  const std::string &output = m.output, &exact = m.exact;
  const bool plots = m.plots;
  const auto t0 = std::chrono::steady_clock::now();
  nlohmann::ordered_json study;
  try {
    std::ifstream in(fs::path(dirs.front()) / "study.json");
    study = nlohmann::ordered_json::parse(in);
  } catch (const std::exception& e) {
    throw StudyError(dirs.front() + "/study.json: not a study file (" + e.what() + ")");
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
    throw StudyError(dirs.front() + "/study.json: arguments do not parse (" + e.what() + ")");
  }
  ExperimentConfig config = resolve_study(o);
  const fs::path dir = exact.empty() ? runtime::stamped_folder(output, config.name + "-merged") : fs::path(exact);
  std::vector<TrialResult> results;
  try {
    results = merge_trial_records(dirs, config, trial_plan(config));
    claim_study_folder(dir.string(), study_file_text(config, o));
    for (const auto& r : results) save_trial_record(dir.string(), r);
  } catch (const std::exception& e) {
    throw StudyError(e.what());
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

}  // namespace snake_dc::experiment
