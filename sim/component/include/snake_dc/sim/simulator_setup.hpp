#pragma once
/// The simulator's parameters made into what runs: the settings as the table read them, the
/// world file loaded, the physics parameters with the robot file found, the loop's timing. The
/// component and snake_experiment's in-process trial build their simulator through it (one
/// way), as the controller's controller_setup.hpp.

#include <string>

#include "snake_dc/runtime/parameters.hpp"
#include "snake_dc/sim/simulator_settings.hpp"
#include "snake_dc/sim/snake_simulator.hpp"

namespace snake_dc::sim {

/// Everything the simulator's parameters describe: the settings (each value said once, in the
/// table) and what is made of them.
struct SimulatorSetup {
  SimulatorSettings settings;         ///< the parameters as read (simulator_settings.hpp's table)
  WorldConfig world;                  ///< world_file's, with the seed and start overrides
  SimParams params;                   ///< settings.sim with robot_urdf the found robot_file
  std::string world_file;             ///< the world file's resolved path
  int steps_per_period = 0;           ///< physics steps per control period
  bool lockstep = true;               ///< mode "lockstep": one control period per answered feedback
  double idle_feedback_period = 0.0;  ///< s (wall clock) between feedbacks while paused
};

/// Builds the setup from validated parameters. Throws std::runtime_error naming the parameter or
/// the world file's key.
SimulatorSetup simulator_setup_from(const runtime::Parameters& parameters);

}  // namespace snake_dc::sim
