#pragma once
// What the simulator's tests share: the robot, the shipped worlds, commands that hold every module.

#include <string>
#include <vector>

#include "../helpers/test_support.hpp"
#include "snake_dc/sim/snake_simulator.hpp"

namespace snake_dc::test {

inline sim::SimParams sim_params() {
  sim::SimParams p;
  p.robot_urdf = source("config/robots/sea_snake.urdf");
  return p;
}

inline sim::WorldConfig shipped_world(const std::string& name) {
  return sim::load_world_config(source("config/worlds/" + name + ".yaml"));
}

/// Position commands holding every one of `n` modules at `q` rad.
inline std::vector<modules::RawCommand> hold_all(int n, double q = 0.0) {
  std::vector<modules::RawCommand> c;
  for (int i = 0; i < n; ++i)
    c.push_back({static_cast<std::uint16_t>(i + 1), modules::ModuleMode::kPosition, q, 0.0, 7.0});
  return c;
}

}  // namespace snake_dc::test
