#pragma once
// Reading a snake_launch run folder's ground_truth.csv while it is written and after: the body's
// heading (geometry::body_heading of the link positions) over sim time.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "snake_dc/geometry/body_attitude.hpp"

namespace snake_dc::test {

namespace fs = std::filesystem;

/// (t, heading) of each complete row of the one run under `out` of the run's ground_truth.csv so far.
inline std::vector<std::pair<double, double>> headings(const fs::path& out) {
  std::vector<std::pair<double, double>> series;
  if (!fs::exists(out)) return series;
  for (const auto& run : fs::directory_iterator(out)) {
    std::ifstream in(run.path() / "ground_truth.csv");
    std::string line;
    if (!std::getline(in, line)) continue;
    std::vector<std::string> header;
    for (std::stringstream s(line); std::getline(s, line, ',');) header.push_back(line);
    const auto column = [&](const std::string& name) {
      return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
    };
    std::vector<std::size_t> xs, ys;
    for (int k = 0; column("x" + std::to_string(k)) < header.size(); ++k) {
      xs.push_back(column("x" + std::to_string(k)));
      ys.push_back(column("y" + std::to_string(k)));
    }
    while (std::getline(in, line)) {
      std::vector<double> cells;
      for (std::stringstream s(line); std::getline(s, line, ',');) cells.push_back(std::atof(line.c_str()));
      if (cells.size() < header.size()) break;  // a row still being written
      std::vector<Eigen::Vector3d> links;
      for (std::size_t k = 0; k < xs.size(); ++k) links.emplace_back(cells[xs[k]], cells[ys[k]], 0.0);
      series.emplace_back(cells[0], snake_dc::geometry::body_heading(links));
    }
  }
  return series;
}

/// Unwrapped heading change between sim times a and b, rad (> 0: counter-clockwise).
inline double turned(const std::vector<std::pair<double, double>>& series, double a, double b) {
  double total = 0;
  for (std::size_t i = 1; i < series.size(); ++i)
    if (series[i].first > a && series[i].first <= b)
      total += snake_dc::geometry::angle_step(series[i - 1].second, series[i].second);
  return total;
}

/// Sim time of the last complete row of the run's ground_truth.csv (only the file's tail is read), or -1.
inline double last_ground_truth_time(const fs::path& out) {
  if (!fs::exists(out)) return -1.0;
  for (const auto& run : fs::directory_iterator(out)) {
    std::ifstream in(run.path() / "ground_truth.csv", std::ios::ate);
    const auto size = static_cast<std::streamoff>(in.tellg());
    if (size < 2) return -1.0;
    const std::streamoff from = std::max<std::streamoff>(0, size - 8192);
    in.seekg(from);
    std::string tail((std::istreambuf_iterator<char>(in)), {});
    const auto end = tail.rfind('\n');
    const auto begin = tail.rfind('\n', end == std::string::npos || end == 0 ? std::string::npos : end - 1);
    if (end == std::string::npos || begin == std::string::npos) return -1.0;
    return std::atof(tail.c_str() + begin + 1);
  }
  return -1.0;
}

}  // namespace snake_dc::test
