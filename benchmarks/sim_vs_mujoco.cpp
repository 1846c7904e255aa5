// The simulator against MuJoCo on the same scene, in one run: for each world, the same obstacles
// (our worlds' pegs and rocks, placed from the world's seed), the same 16-module chain of
// capsules (2.55 cm radius, alternating lateral/dorsal joints) from the same start pose, 1 ms
// step, one core, an open-loop serpenoid. MuJoCo 2.2.2 (Debian libmujoco-dev) is set up as
// ../shared/anchors/mujoco is (Euler, pyramidal cones, condim 3, saturated PD torques); ours is
// the simulator as the experiments run it (SEA actuators, the control core's set points every
// 5 ms). Runs alternate between the two engines; prints per engine the real-time factor (median
// and range over runs), the step time's median and p99, the mean contact count, and the ratio
// of the median real-time factors.
//   sim_vs_mujoco [--seconds S] [--runs N] [--robot URDF] WORLD.yaml...
#include <mujoco/mujoco.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "open_loop_serpenoid.hpp"
#include "snake_dc/runtime/command_line.hpp"
#include "snake_dc/sim/snake_simulator.hpp"

using namespace snake_dc;
namespace fs = std::filesystem;

namespace {

constexpr double kStep = 0.001;
constexpr double kRadius = 0.0255;

struct Timing {
  double rtf = 0;
  std::vector<double> steps_us;
  double contacts = 0;  ///< mean per step
};

/// MJCF of `world`'s obstacles and the chain at `start` (the head at the start point, the body
/// behind it along -heading, as our simulator places it).
std::string mujoco_scene(const sim::WorldConfig& world, const std::vector<sim::Obstacle>& obstacles,
                         const sim::StartPose& start, double height) {
  std::ostringstream x;
  x.precision(9);
  x << "<mujoco model=\"" << world.name << "\"><compiler autolimits=\"true\"/>"
    << "<option timestep=\"" << kStep << "\" integrator=\"Euler\" cone=\"pyramidal\"/>"
    << "<default><geom friction=\"0.6 0.005 0.0001\" condim=\"3\"/></default><worldbody>"
    << "<geom name=\"floor\" type=\"plane\" size=\"40 40 0.1\"/>";
  for (const auto& o : obstacles) {
    if (o.radius > 0) {
      // Pegs: cylinders standing on the floor in 3D (as ../shared/anchors/mujoco/make_peg_array_3d.py),
      // capsules for the planar field (the body cannot reach a top there).
      x << "<geom type=\"" << (world.physics == sim::Physics::k3d ? "cylinder" : "capsule") << "\" size=\"" << o.radius
        << " " << o.z << "\" pos=\"" << o.x << " " << o.y << " " << o.z << "\"/>";
    } else {
      const Eigen::Quaterniond q(Eigen::AngleAxisd(o.yaw, Eigen::Vector3d::UnitZ()) *
                                 Eigen::AngleAxisd(o.pitch, Eigen::Vector3d::UnitY()) *
                                 Eigen::AngleAxisd(o.roll, Eigen::Vector3d::UnitX()));
      x << "<geom type=\"box\" size=\"" << o.sx / 2 << " " << o.sy / 2 << " " << o.sz / 2 << "\" pos=\"" << o.x << " "
        << o.y << " " << o.z << "\" quat=\"" << q.w() << " " << q.x() << " " << q.y() << " " << q.z() << "\"/>";
    }
  }
  const Eigen::Quaterniond heading(Eigen::AngleAxisd(start.heading, Eigen::Vector3d::UnitZ()));
  x << "<body name=\"link_00\" pos=\"" << start.x << " " << start.y << " " << height << "\" quat=\"" << heading.w()
    << " 0 0 " << heading.z() << "\"><freejoint/>"
    << "<geom type=\"capsule\" fromto=\"0 0 0 -0.032 0 0\" size=\"" << kRadius << "\" mass=\"0.1\"/>";
  for (int i = 1; i <= 16; ++i)
    x << "<body name=\"link_" << (i < 10 ? "0" : "") << i << "\" pos=\"" << (i == 1 ? -0.032 : -0.064)
      << " 0 0\"><joint name=\"j" << i << "\" axis=\"" << (i % 2 ? "0 0 1" : "0 1 0")
      << "\" range=\"-1.5708 1.5708\" damping=\"0.05\"/><geom type=\"capsule\" fromto=\"0 0 0 -0.064 0 0\" size=\""
      << kRadius << "\" mass=\"0.205\"/>";
  for (int i = 0; i <= 16; ++i) x << "</body>";
  x << "</worldbody><contact>";
  for (int i = 0; i < 16; ++i)
    x << "<exclude body1=\"link_" << (i < 10 ? "0" : "") << i << "\" body2=\"link_" << (i + 1 < 10 ? "0" : "") << i + 1
      << "\"/>";
  x << "</contact><actuator>";
  for (int i = 1; i <= 16; ++i) x << "<motor joint=\"j" << i << "\" ctrlrange=\"-7 7\"/>";
  x << "</actuator></mujoco>";
  return x.str();
}

/// Times `seconds` of 1 ms steps, each one `step(k)`, which returns that step's contact count.
template <class Step>
Timing time_steps(double seconds, Step step) {
  Timing t;
  const long steps = std::lround(seconds / kStep);
  t.steps_us.reserve(static_cast<std::size_t>(steps));
  double contacts = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (long k = 0; k < steps; ++k) {
    const auto a = std::chrono::steady_clock::now();
    contacts += step(k);
    t.steps_us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - a).count());
  }
  t.rtf = seconds / std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  t.contacts = contacts / static_cast<double>(steps);
  return t;
}

Timing time_mujoco(const std::string& xml_file, bool planar_wave, double seconds) {
  char error[1000] = "";
  mjModel* m = mj_loadXML(xml_file.c_str(), nullptr, error, sizeof(error));
  if (!m) throw std::runtime_error(xml_file + ": " + error);
  mjData* d = mj_makeData(m);
  const Timing t = time_steps(seconds, [&](long s) {
    const double time = static_cast<double>(s) * kStep;
    for (int i = 1; i <= 16; ++i) {  // the anchors' drive: a serpenoid through a saturated PD
      const double phase = 2 * M_PI * i / 15.0 - 1.5 * time;
      const double target = i % 2 ? 0.628 * std::sin(phase) : (planar_wave ? 0.0 : 0.2 * std::sin(phase));
      const double f = 20 * (target - d->qpos[7 + i - 1]) - 0.5 * d->qvel[6 + i - 1];
      d->ctrl[i - 1] = std::clamp(f, -7.0, 7.0);
    }
    mj_step(m, d);
    return static_cast<double>(d->ncon);
  });
  mj_deleteData(d);
  mj_deleteModel(m);
  return t;
}

Timing time_ours(const sim::WorldConfig& world, const sim::SimParams& params, double seconds) {
  sim::SnakeSimulator simulator(world, params);
  benchmarks::OpenLoopSerpenoid drive(simulator);
  return time_steps(seconds, [&](long) {
    drive.step();
    return static_cast<double>(simulator.contact_count());
  });
}

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())))];
}

}  // namespace

int main(int argc, char** argv) {
  double seconds = 10.0;
  int runs = 3;
  std::string robot = "config/robots/sea_snake.urdf";
  std::vector<std::string> worlds;
  CLI::App app("The simulator against MuJoCo on the same scenes, alternating runs, one core.", "sim_vs_mujoco");
  app.add_option("--seconds", seconds, "Sim seconds per run")->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--runs", runs, "Runs per engine and world")->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--robot", robot, "Our robot model")->capture_default_str()->check(CLI::ExistingFile);
  app.add_option("worlds", worlds, "World files")->required()->check(CLI::ExistingFile);
  if (auto code = runtime::parse_command_line(app, argc, argv)) return *code;
  std::printf("%-22s %-8s %8s %8s %8s %10s %10s %9s\n", "world", "engine", "RTF med", "RTF min", "RTF max", "step med",
              "step p99", "contacts");
  for (const auto& path : worlds) {
    const auto world = sim::load_world_config(path);
    sim::SimParams params;
    params.robot_urdf = robot;
    const bool planar = world.physics == sim::Physics::kPlanar;
    std::string xml_file;
    {
      sim::SnakeSimulator placed(world, params);  // the start pose our simulator draws
      const double height =
          world.terrain != sim::Terrain::kRockPile ? kRadius + 0.001 : world.rocks.size_max + kRadius + 0.01;
      xml_file = (fs::temp_directory_path() / ("sim_vs_mujoco_" + world.name + ".xml")).string();
      std::ofstream(xml_file) << mujoco_scene(world, placed.obstacles(), placed.start(), height);
    }
    std::vector<Timing> ours, theirs;
    for (int r = 0; r < runs; ++r) {
      ours.push_back(time_ours(world, params, seconds));
      theirs.push_back(time_mujoco(xml_file, planar, seconds));
    }
    double median_rtf[2] = {0, 0};
    for (int e = 0; e < 2; ++e) {
      const auto& list = e == 0 ? ours : theirs;
      std::vector<double> rtf, steps;
      double contacts = 0;
      for (const auto& t : list) {
        rtf.push_back(t.rtf);
        steps.insert(steps.end(), t.steps_us.begin(), t.steps_us.end());
        contacts += t.contacts / static_cast<double>(list.size());
      }
      std::sort(rtf.begin(), rtf.end());
      median_rtf[e] = rtf[rtf.size() / 2];
      std::printf("%-22s %-8s %8.1f %8.1f %8.1f %8.1f us %7.1f us %9.1f\n", world.name.c_str(),
                  e == 0 ? "snake_dc" : "mujoco", median_rtf[e], rtf.front(), rtf.back(), quantile(steps, 0.5),
                  quantile(steps, 0.99), contacts);
    }
    std::printf("%-22s ratio of median RTFs (snake_dc / mujoco): %.2fx\n", world.name.c_str(),
                median_rtf[0] / median_rtf[1]);
    std::fflush(stdout);
  }
  return 0;
}
