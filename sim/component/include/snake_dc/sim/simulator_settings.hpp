#pragma once
/// The simulator's settings and the one table that declares them as ROS 2 parameters.

#include <cstdint>
#include <string>

#include "snake_dc/runtime/parameter_table.hpp"
#include "snake_dc/sim/snake_simulator.hpp"

namespace snake_dc::sim {

/// Everything the simulator's parameters set, as given (simulator_setup_from derives the rest).
struct SimulatorSettings {
  std::string world_file = "worlds/peg_array.yaml";  ///< found under config/
  std::string robot_file = "robots/sea_snake.urdf";  ///< found under config/
  std::string mode = "lockstep";                     ///< lockstep | realtime
  double control_period = 0.005;                     ///< s between module feedbacks
  std::int64_t seed = -1;                            ///< world seed (-1: the world file's)
  bool random_start = false;                         ///< draw the start pose from the seed
  std::int64_t start_seed = -1;                      ///< (-1: the world file's)
  SimParams sim;                                     ///< physics, modules, sensing, contacts
  double ground_truth_period = 0.02;                 ///< s of sim time
  double idle_feedback_rate = 50.0;                  ///< Hz (wall clock) while paused
  std::string latency_report;                        ///< file for loop-latency statistics
  double latency_warmup = 1.0;                       ///< s of sim time before latency counts
};

/// Name, member, description (units), range and liveness of every simulator parameter.
const runtime::ParameterTable<SimulatorSettings>& simulator_parameter_table();

/// The simulator's parameter declarations (the table's).
runtime::ParameterDeclarations declare_simulator_parameters();

}  // namespace snake_dc::sim
