// snake_experiment, the command line: worker processes against one, shards merged against one
// machine, a resumed study, and the folder it writes.
#include <gtest/gtest.h>
#include <signal.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "../helpers/test_support.hpp"
#include "snake_dc/experiment/closed_loop_trial.hpp"
#include "snake_dc/experiment/experiment_report.hpp"
#include "snake_dc/experiment/trial_record.hpp"
#include "snake_dc/runtime/child_process.hpp"

using namespace snake_dc;
using namespace snake_dc::experiment;
using namespace snake_dc::test;
namespace fs = std::filesystem;

namespace {

// The calibration's drift measured for 2 s, not the file's 120 s: these tests are about how a
// study runs, not about the drift.
const std::vector<std::string> kSmallStudy = {
    "--duration", "1", "--poses", "2", "--trials", "1", "--strategies", "nc,pdc", "--calibration-drift", "2"};

/// Runs snake_experiment on the peg array with `args`; expects exit code `code`.
void run_experiment(std::vector<std::string> args, int code = 0,
                    std::chrono::seconds timeout = std::chrono::seconds(120)) {
  args.insert(args.begin(), {built("snake_experiment"), source("config/experiments/peg_array.yaml")});
  std::string output;
  EXPECT_EQ(run_command(args, output, timeout), code) << output;
}

std::string file_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The files that must be the same bits however the study ran.
void expect_same_results(const fs::path& a, const fs::path& b, bool figure = true) {
  for (const char* name : {"trials.csv", "summary.json", "open_ground.csv", "trajectories/pdc_p1_t0.csv"}) {
    ASSERT_TRUE(fs::exists(a / name)) << a / name;
    EXPECT_EQ(file_text(a / name), file_text(b / name)) << name;
  }
  if (figure) {
    EXPECT_EQ(file_text(a / "fig6.png"), file_text(b / "fig6.png"));
  }
}

std::string temp(const std::string& name) { return (fs::temp_directory_path() / fresh(name)).string(); }

}  // namespace

TEST(SnakeExperiment, WorkerProcessesGiveTheResultsOfOne) {
  const std::string one = temp("experiment_j1"), two = temp("experiment_j2");
  auto args = kSmallStudy;
  args.insert(args.end(), {"--no-plots", "--jobs", "1", "--dir", one});
  run_experiment(args);
  args = kSmallStudy;
  args.insert(args.end(), {"--no-plots", "--jobs", "2", "--dir", two});
  run_experiment(args);
  const std::string rows = file_text(fs::path(one) / "trials.csv");
  EXPECT_EQ(std::count(rows.begin(), rows.end(), '\n'), 5);  // header + 2 strategies x 2 poses
  expect_same_results(one, two, false);                      // every bit: the wall times are in timing.csv
}

TEST(SnakeExperiment, ShardsMergedAreTheOneMachineStudyBitForBit) {
  const std::string whole = temp("experiment_whole");
  auto args = kSmallStudy;
  args.insert(args.end(), {"--dir", whole});
  run_experiment(args);
  std::vector<std::string> merge = {built("snake_experiment"), "merge"};
  for (int k = 1; k <= 3; ++k) {  // 4 trials in 3 shards: 2, 1, 1
    const std::string shard = temp("experiment_shard" + std::to_string(k));
    args = kSmallStudy;
    args.insert(args.end(), {"--shard", std::to_string(k) + "/3", "--dir", shard, "--jobs", "1"});
    run_experiment(args);
    EXPECT_EQ(std::distance(fs::directory_iterator(fs::path(shard) / "records"), fs::directory_iterator()),
              k == 1 ? 2 : 1);
    merge.push_back(shard);
  }
  const std::string merged = temp("experiment_merged");
  std::string output;
  auto partial = merge;
  partial.pop_back();
  partial.insert(partial.end(), {"--dir", merged + "_partial"});
  EXPECT_EQ(run_command(partial, output), 2);
  EXPECT_NE(output.find("snake_experiment: 1 of 4 trials have no record in these folders (2): run them with --resume"),
            std::string::npos)
      << output;
  merge.insert(merge.end(), {"--dir", merged});
  ASSERT_EQ(run_command(merge, output, std::chrono::seconds(60)), 0) << output;
  expect_same_results(whole, merged);
}

TEST(SnakeExperiment, AStudyWhoseWorkerWasKilledResumesWithoutRedoingItsTrials) {
  const std::string whole = temp("experiment_uninterrupted"), cut = temp("experiment_interrupted");
  // Trials of 60 s (about 1.5 s each here): long enough that the kill lands while a worker has
  // trials left, on a fast machine too.
  std::vector<std::string> study = {"--duration", "60",           "--poses", "2",          "--trials",
                                    "2",          "--strategies", "nc,pdc",  "--no-plots", "--calibration-drift",
                                    "2"};
  auto args = study;
  args.insert(args.end(), {"--dir", whole});
  run_experiment(args);
  // The same study; one worker is killed once it has delivered a trial.
  std::vector<std::string> argv = {built("snake_experiment"), source("config/experiments/peg_array.yaml")};
  argv.insert(argv.end(), study.begin(), study.end());
  argv.insert(argv.end(), {"--dir", cut, "--jobs", "2"});
  const pid_t parent = runtime::spawn_process(argv, cut + ".log");
  ASSERT_GT(parent, 0);
  auto records = [&] {
    if (!fs::exists(fs::path(cut) / "records")) return 0L;
    return static_cast<long>(
        std::distance(fs::directory_iterator(fs::path(cut) / "records"), fs::directory_iterator()));
  };
  ASSERT_TRUE(wait_until([&] { return records() >= 1; }, std::chrono::seconds(60)));
  // The worker's pid as the study printed it (not /proc: a CI sandbox may show another pid namespace's).
  const std::string announced = "snake_experiment: worker processes: ";
  const std::string log = file_text(cut + ".log");
  const auto at = log.find(announced);
  ASSERT_NE(at, std::string::npos) << log;
  const pid_t worker = static_cast<pid_t>(std::stol(log.substr(at + announced.size())));
  ASSERT_GT(worker, 0);
  ASSERT_EQ(::kill(worker, SIGKILL), 0);
  EXPECT_EQ(runtime::wait_process(parent), 1);  // the killed worker's trials: "no result"
  const long kept = records();
  EXPECT_GE(kept, 1);
  EXPECT_LT(kept, 8);
  EXPECT_NE(file_text(cut + ".log").find("its worker process died"), std::string::npos);
  std::map<std::string, fs::file_time_type> before;
  for (const auto& e : fs::directory_iterator(fs::path(cut) / "records"))
    before[e.path().string()] = e.last_write_time();
  std::string output;
  argv = {built("snake_experiment"), source("config/experiments/peg_array.yaml")};
  argv.insert(argv.end(), study.begin(), study.end());
  argv.insert(argv.end(), {"--resume", cut});
  ASSERT_EQ(run_command(argv, output, std::chrono::seconds(120)), 0) << output;
  EXPECT_NE(output.find("resuming: " + std::to_string(kept) + " of them already in"), std::string::npos) << output;
  for (const auto& [path, time] : before) EXPECT_EQ(fs::last_write_time(path), time) << path << " was run again";
  expect_same_results(whole, cut, false);
  // A resume with another study's command line is refused, and changes nothing.
  argv = {built("snake_experiment"),
          source("config/experiments/peg_array.yaml"),
          "--duration",
          "61",
          "--poses",
          "2",
          "--trials",
          "2",
          "--strategies",
          "nc,pdc",
          "--calibration-drift",
          "2",
          "--resume",
          cut};
  EXPECT_EQ(run_command(argv, output), 2);
  EXPECT_NE(output.find(cut + "/study.json: another study (key /study/duration: this run has 61.0, the folder 60.0)"),
            std::string::npos)
      << output;
}

TEST(SnakeExperiment, WritesOneRowPerTrialTheSummaryAndTheFigure) {
  const std::string out = (fs::temp_directory_path() / fresh("experiment_cli")).string();
  std::string output;
  const int code = run_command(
      {built("snake_experiment"), source("config/experiments/peg_array.yaml"), "--duration", "1", "--poses", "2",
       "--trials", "1", "--strategies", "nc,pdc", "--calibration-drift", "2", "--output", out, "--jobs", "2"},
      output, std::chrono::seconds(120));
  ASSERT_EQ(code, 0) << output;
  ASSERT_EQ(std::distance(fs::directory_iterator(out), fs::directory_iterator()), 1);
  const fs::path dir = fs::directory_iterator(out)->path();
  std::ifstream trials(dir / "trials.csv");
  std::string line;
  std::vector<std::string> rows;
  while (std::getline(trials, line)) rows.push_back(line);
  ASSERT_EQ(rows.size(), 5u);  // header + 2 strategies x 2 poses x 1 trial
  EXPECT_EQ(rows[1].rfind("0,nc,0,0,", 0), 0u);
  EXPECT_EQ(rows[4].rfind("3,pdc,1,0,", 0), 0u);
  std::ifstream json(dir / "summary.json");
  const auto summary = nlohmann::json::parse(json);  // an independent reader of what we wrote
  ASSERT_EQ(summary["strategies"].size(), 2u);
  EXPECT_EQ(summary["strategies"][1]["strategy"], "pdc");
  EXPECT_EQ(summary["strategies"][1]["trials"], 2);
  EXPECT_EQ(summary["strategies"][1]["failed"], 0);
  EXPECT_EQ(summary["strategies"][1]["pose_mean_velocity"].size(), 2u);
  EXPECT_EQ(summary["trials"], 4);
  EXPECT_EQ(summary["poses"], 2);
  EXPECT_TRUE(fs::exists(dir / "trajectories" / "pdc_p1_t0.csv"));
  EXPECT_TRUE(fs::exists(dir / "fig6.png")) << output;
  EXPECT_NE(output.find("strategy  trials v mean[cm/s]"), std::string::npos) << output;

  EXPECT_EQ(
      run_command({built("snake_experiment"), source("config/experiments/peg_array.yaml"), "--strategies", "fast"},
                  output),
      2);
  EXPECT_NE(output.find("snake_experiment: --strategies: expected nc, pdc, ndc, ds or ds_pdc, got 'fast'"),
            std::string::npos);
}
