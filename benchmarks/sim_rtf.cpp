// Simulator real-time factor per world: an open-loop serpenoid (the control core with zero
// torque) drives the SEA snake at a 1 ms physics step, 5 ms control period. Prints the median,
// min and max RTF over several runs, and the geometric centre's displacement as a sanity check.
//   sim_rtf [--seconds S] [--runs N] WORLD.yaml...
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "open_loop_serpenoid.hpp"
#include "snake_dc/runtime/command_line.hpp"
#include "snake_dc/sim/snake_simulator.hpp"

using namespace snake_dc;

int main(int argc, char** argv) {
  double seconds = 20.0;
  int runs = 3;
  std::vector<std::string> worlds;
  CLI::App app("Simulator real-time factor per world (open-loop serpenoid, 1 ms physics step).", "sim_rtf");
  app.add_option("--seconds", seconds, "Sim seconds per run")->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--runs", runs, "Runs per world")->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("worlds", worlds, "World files")->required()->check(CLI::ExistingFile);
  if (auto code = runtime::parse_command_line(app, argc, argv)) return *code;
  const char* urdf = std::getenv("SNAKE_DC_URDF");
  std::printf("%-14s %8s %8s %8s %10s %10s %9s\n", "world", "RTF med", "RTF min", "RTF max", "steps/s", "moved [m]",
              "contacts");
  for (const auto& path : worlds) {
    const auto world = sim::load_world_config(path);
    std::vector<double> rtf;
    double moved = 0.0;
    std::size_t contacts = 0;
    for (int r = 0; r < runs; ++r) {
      sim::SimParams params;
      params.robot_urdf = urdf ? urdf : "config/robots/sea_snake.urdf";
      sim::SnakeSimulator simulator(world, params);
      benchmarks::OpenLoopSerpenoid drive(simulator);
      const auto start = simulator.body().geometric_center;
      const auto steps = static_cast<long>(seconds / params.physics_step);
      const auto t0 = std::chrono::steady_clock::now();
      for (long k = 0; k < steps; ++k) {
        drive.step();
        contacts = std::max(contacts, simulator.contact_count());
      }
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      rtf.push_back(seconds / wall);
      moved = (simulator.body().geometric_center - start).head<2>().norm();
    }
    std::sort(rtf.begin(), rtf.end());
    std::printf("%-14s %8.1f %8.1f %8.1f %10.0f %10.3f %9zu\n", world.name.c_str(), rtf[rtf.size() / 2], rtf.front(),
                rtf.back(), rtf[rtf.size() / 2] / 0.001, moved, contacts);
  }
  return 0;
}
