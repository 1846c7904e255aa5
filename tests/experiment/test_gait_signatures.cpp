// The gait library's signature motions in the 3D simulator on open ground with the outdoor skin
// (experiments/gaits_flat.yaml: 10 s, NC, both planes active, one start pose), each against what
// the gait is for. Measured by the experiment tool: displacement of the geometric centre along
// and across the start heading, the body's heading change (the planar virtual chassis) and the
// links' roll about their long axes (geometry/body_attitude.hpp).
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

struct Motion {
  double along = 0, across = 0;  ///< centre displacement in the start frame (across > 0: left), m
  double heading_change = 0;     ///< rad, > 0 counter-clockwise
  double roll_travel = 0;        ///< rad
  double path_length = 0;        ///< m
};

std::map<std::string, std::string> row_of(const fs::path& csv) {
  std::ifstream in(csv);
  std::string header, values;
  std::getline(in, header);
  std::getline(in, values);
  std::map<std::string, std::string> row;
  std::stringstream h(header), v(values);
  for (std::string k, x; std::getline(h, k, ',') && std::getline(v, x, ',');) row[k] = x;
  return row;
}

Motion run_gait(const std::vector<std::string>& params) {
  const std::string dir = (fs::temp_directory_path() / fresh("gait_signature")).string();
  std::vector<std::string> argv = {built("snake_experiment"), source("config/experiments/gaits_flat.yaml"),
                                   "--no-plots", "--dir", dir};
  for (const auto& p : params) argv.insert(argv.end(), {"-p", p});
  std::string output;
  EXPECT_EQ(run_command(argv, output, std::chrono::seconds(120)), 0) << output;
  auto r = row_of(fs::path(dir) / "trials.csv");
  EXPECT_EQ(r["error"], "\"\"") << output;
  std::ifstream trajectory(fs::path(dir) / "trajectories" / "nc_p0_t0.csv");
  std::string line;
  std::getline(trajectory, line);
  std::vector<std::array<double, 3>> xy;
  while (std::getline(trajectory, line)) {
    std::stringstream s(line);
    std::array<double, 3> p{};
    char comma;
    s >> p[0] >> comma >> p[1] >> comma >> p[2];
    xy.push_back(p);
  }
  Motion m;
  const double h = std::stod(r["start_heading"]);
  const double dx = xy.back()[1] - xy.front()[1], dy = xy.back()[2] - xy.front()[2];
  m.along = dx * std::cos(h) + dy * std::sin(h);
  m.across = -dx * std::sin(h) + dy * std::cos(h);
  m.heading_change = std::stod(r["heading_change"]);
  m.roll_travel = std::stod(r["roll_travel"]);
  m.path_length = std::stod(r["path_length"]);
  fs::remove_all(dir);
  return m;
}

}  // namespace

TEST(GaitSignatures, LateralUndulationCrawlsAlongTheBodysAxis) {
  const Motion m = run_gait({"controller:gait:=paper_undulation"});
  EXPECT_GT(m.along, 0.25);  // head first (omega > 0): measured 0.40 m in 10 s
  EXPECT_LT(std::abs(m.across), 0.25 * m.along);
  EXPECT_LT(std::abs(m.heading_change), 0.3);
}

TEST(GaitSignatures, SidewindingMovesAcrossTheBody) {
  const Motion m = run_gait({"controller:gait:=sidewinding"});
  EXPECT_GT(m.across, 0.5);  // to the left of the heading for omega > 0 and lateral phase +pi/4: measured 1.78 m
  EXPECT_LT(std::abs(m.along), 0.35 * m.across);
}

TEST(GaitSignatures, RollingRollsAtTheCommandedRateAndTranslatesSideways) {
  const Motion m = run_gait({"controller:gait:=rolling"});  // omega = 2 rad/s: one roll per cycle
  EXPECT_NEAR(m.roll_travel / 10.0, -2.0, 0.2);             // measured -1.94 rad/s
  EXPECT_GT(std::abs(m.across), 0.3);
  EXPECT_LT(std::abs(m.along), 0.3 * std::abs(m.across));
}

TEST(GaitSignatures, OffsetTurningTurnsClockwiseForAPositiveOffsetTighterAsItGrows) {
  // The paper's gait with a lateral offset (the plane parameters as given: gait '').
  const Motion gentle = run_gait({"controller:gait:=''", "controller:lateral.offset:=0.1"});
  const Motion tight = run_gait({"controller:gait:=''", "controller:lateral.offset:=0.2"});
  // A positive joint angle turns each tail-side link counter-clockwise, so the body curves to
  // the right seen from behind the head, and a forward crawl follows it: clockwise.
  EXPECT_LT(gentle.heading_change, -0.3);  // measured -0.63 rad in 10 s
  EXPECT_LT(tight.heading_change, gentle.heading_change);
  const double r_gentle = gentle.path_length / std::abs(gentle.heading_change);
  const double r_tight = tight.path_length / std::abs(tight.heading_change);
  EXPECT_LT(r_tight, 0.6 * r_gentle);  // measured 0.78 m -> 0.36 m
}
