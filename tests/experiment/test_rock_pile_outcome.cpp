// The rock pile's outcome with the 3D contact model (compliant point contacts and stiction
// anchors, sim/core/src/compliant_contact.hpp) against the model it replaced (DART's LCP on ODE
// contacts, commit fbac2ae): the same 40 trials (nc, ndc, pdc, ds x 5 poses x 2 trials x 60 s,
// pose seed 401, trial seed 4: seeds used for nothing else), and per strategy the mean velocity,
// the jams and the peak absitions within the trials' spread of each other. The reference is the
// old model's trials.csv (data/rock_pile_lcp_trials.csv, made by
//   snake_experiment experiments/rock_pile.yaml --poses 5 --trials 2 --duration 60
//                    --pose-seed 401 --trial-seed 4 --strategies nc,ndc,pdc,ds
// at fbac2ae; 8 min on 2 cores, against about 40 s now).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "../helpers/test_support.hpp"

using namespace snake_dc::test;
namespace fs = std::filesystem;

namespace {

/// Per strategy, per column: the values of every trial.
using Columns = std::map<std::string, std::map<std::string, std::vector<double>>>;

Columns read_trials(const fs::path& csv, const std::vector<std::string>& columns) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  for (std::stringstream s(line); std::getline(s, line, ',');) header.push_back(line);
  Columns out;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    for (std::stringstream s(line); std::getline(s, line, ',');) cells.push_back(line);
    std::map<std::string, std::string> row;
    for (std::size_t k = 0; k < header.size() && k < cells.size(); ++k) row[header[k]] = cells[k];
    for (const auto& c : columns) out[row["strategy"]][c].push_back(std::stod(row.at(c)));
  }
  return out;
}

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

double stdev(const std::vector<double>& v) {
  const double m = mean(v);
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

}  // namespace

TEST(RockPileOutcome, TheContactModelKeepsEachStrategysStatisticsWithinTheTrialSpread) {
  const std::string dir = (fs::temp_directory_path() / fresh("rock_pile_outcome")).string();
  std::string output;
  // The reference's robot and controller (before issue 26's defaults): no motor speed limit, this
  // project's admittance gains, the calibration on planar open ground. This test is about the
  // contact model alone.
  ASSERT_EQ(run_command({built("snake_experiment"),
                         source("config/experiments/rock_pile.yaml"),
                         "--poses",
                         "5",
                         "--trials",
                         "2",
                         "--duration",
                         "60",
                         "--pose-seed",
                         "401",
                         "--trial-seed",
                         "4",
                         "--strategies",
                         "nc,ndc,pdc,ds",
                         "--no-plots",
                         "--dir",
                         dir,
                         "--calibrate-on",
                         "worlds/flat_rock_pile.yaml",
                         "-p",
                         "sim:actuator.max_velocity:=0.0",
                         "-p",
                         "controller:lateral.mass:=0.5",
                         "-p",
                         "controller:lateral.stiffness:=5.0",
                         "-p",
                         "controller:dorsal.mass:=0.5",
                         "-p",
                         "controller:dorsal.stiffness:=5.0"},
                        output, std::chrono::seconds(600)),
            0)
      << output;
  const std::vector<std::string> columns = {"mean_velocity", "jams", "absition_peak_lateral", "absition_peak_dorsal"};
  const Columns now = read_trials(fs::path(dir) / "trials.csv", columns);
  const Columns before = read_trials(source("tests/experiment/data/rock_pile_lcp_trials.csv"), columns);
  ASSERT_EQ(now.size(), 4u);
  for (const auto& [strategy, values] : before) {
    for (const auto& c : columns) {
      const auto& a = values.at(c);
      const auto& b = now.at(strategy).at(c);
      ASSERT_EQ(a.size(), 10u);
      ASSERT_EQ(b.size(), 10u);
      // Within the spread: the difference of the means no larger than the pooled trial-to-trial
      // standard deviation. Measured: at most 0.77 of it (ndc's velocity, 1.18 -> 0.75 cm/s);
      // the outcome hardly depends on the contact spring (2e4-1e5 N/m, damping 10-100 all pass),
      // but it does on friction: the skin's lateral coefficient 0.2 instead of 0.3 fails by 2-3.5
      // spreads in every strategy's velocity (docs/performance.md "3D contact model").
      const double spread = std::sqrt(0.5 * (stdev(a) * stdev(a) + stdev(b) * stdev(b)));
      EXPECT_LE(std::abs(mean(b) - mean(a)), spread)
          << strategy << " " << c << ": " << mean(a) << " before, " << mean(b) << " now, spread " << spread;
    }
  }
}
