// Control core step time: 16 modules, 3+ windows per plane, both planes, strategy ds, torques
// that keep the admittance busy. Prints the median, p99 and max of 10^6 individually timed
// steps (clock overhead included, measured and printed), then runs the Google Benchmark version.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include "snake_dc/controller/directional_compliance_controller.hpp"

using namespace snake_dc::controller;

namespace {

ControllerParams spatial() {
  ControllerParams p;
  p.planar = false;
  p.dorsal.gait.amplitude = 0.0;
  p.strategy = Strategy::kDynamicalSystem;
  return p;
}

void BM_ControlStep(benchmark::State& state) {
  DirectionalComplianceController c(spatial());
  Eigen::VectorXd q = Eigen::VectorXd::Zero(16), tau(16);
  for (int i = 0; i < 16; ++i) tau[i] = 0.3 * std::sin(0.7 * i);
  double t = 0.0;
  for (auto _ : state) {
    t += 0.005;
    tau[static_cast<Eigen::Index>(state.iterations() % 16)] += 1e-3;
    benchmark::DoNotOptimize(c.step(t, q, tau));
    benchmark::DoNotOptimize(c.setpoints().data());
  }
}
BENCHMARK(BM_ControlStep);

void percentile_harness() {
  using Clock = std::chrono::steady_clock;
  constexpr int kSteps = 1000000;
  DirectionalComplianceController c(spatial());
  Eigen::VectorXd q = Eigen::VectorXd::Zero(16), tau(16);
  std::vector<double> ns(kSteps);
  std::vector<double> overhead(10000);
  for (auto& o : overhead) {
    const auto a = Clock::now();
    const auto b = Clock::now();
    o = std::chrono::duration<double, std::nano>(b - a).count();
  }
  for (int k = 0; k < kSteps; ++k) {
    const double t = k * 0.005;
    for (int i = 0; i < 16; ++i) tau[i] = 0.8 * std::sin(0.9 * t + 0.7 * i);
    const auto a = Clock::now();
    c.step(t, q, tau);
    const auto b = Clock::now();
    ns[static_cast<std::size_t>(k)] = std::chrono::duration<double, std::nano>(b - a).count();
  }
  auto pct = [](std::vector<double> v, double p) {
    std::sort(v.begin(), v.end());
    return v[static_cast<std::size_t>(p * static_cast<double>(v.size() - 1))];
  };
  std::printf(
      "control step (16 modules, both planes, ds), %d steps: median %.0f ns, p99 %.0f ns, max %.0f ns "
      "(clock overhead median %.0f ns, included)\n",
      kSteps, pct(ns, 0.5), pct(ns, 0.99), pct(ns, 1.0), pct(overhead, 0.5));
}

}  // namespace

int main(int argc, char** argv) {
  // Google Benchmark's own flags (--help prints them and exits 0); anything else is refused.
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
  percentile_harness();
  benchmark::RunSpecifiedBenchmarks();
  return 0;
}
