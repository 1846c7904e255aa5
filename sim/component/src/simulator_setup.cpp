#include "snake_dc/sim/simulator_setup.hpp"

#include <cmath>
#include <stdexcept>

#include "snake_dc/runtime/config_files.hpp"

namespace snake_dc::sim {

SimulatorSetup simulator_setup_from(const runtime::Parameters& p) {
  SimulatorSetup setup;
  setup.settings = simulator_parameter_table().read(p);
  const SimulatorSettings& settings = setup.settings;
  const std::string world_file = runtime::find_config_file(settings.world_file);
  const std::string robot_file = runtime::find_config_file(settings.robot_file);
  if (world_file.empty())
    throw std::runtime_error("parameter 'world_file': no such file '" + settings.world_file + "'");
  if (robot_file.empty())
    throw std::runtime_error("parameter 'robot_file': no such file '" + settings.robot_file + "'");
  setup.world_file = world_file;
  const double physics_step = settings.sim.physics_step;
  const double ratio = settings.control_period / physics_step;
  if (std::abs(ratio - std::round(ratio)) > 1e-6)
    throw std::runtime_error("parameter 'control_period': expected a whole multiple of physics_step (" +
                             std::to_string(physics_step) + " s), got " + std::to_string(settings.control_period) +
                             " s");
  setup.steps_per_period = static_cast<int>(std::lround(ratio));
  setup.world = load_world_config(world_file);
  if (settings.seed >= 0) setup.world.seed = static_cast<std::uint64_t>(settings.seed);
  if (settings.random_start) setup.world.start.random = true;
  if (settings.start_seed >= 0) setup.world.start.seed = static_cast<std::uint64_t>(settings.start_seed);
  setup.params = settings.sim;
  setup.params.robot_urdf = robot_file;
  setup.lockstep = settings.mode == "lockstep";
  setup.idle_feedback_period = 1.0 / settings.idle_feedback_rate;
  return setup;
}

}  // namespace snake_dc::sim
