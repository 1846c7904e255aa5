#include "snake_dc/launch/run_artifacts.hpp"

#include <fstream>
#include <iostream>

#include "snake_dc/controller/controller_component.hpp"
#include "snake_dc/runtime/config_files.hpp"
#include "snake_dc/runtime/ros_names.hpp"
#include "snake_dc/sim/simulator_component.hpp"
#include "snake_dc/sim/simulator_settings.hpp"

namespace snake_dc::launch {

using runtime::node_fqn;
using runtime::Parameters;

void summarize_controller(const LaunchSpec& spec, RunSummary& summary) {
  control::ControllerParams cp;
  try {
    for (const auto& n : spec.nodes)
      if (n.executable == "snake_controller") {
        cp = controller::controller_params_from(Parameters::load(controller::declare_controller_parameters(), n.params,
                                                                 node_fqn(spec.ns, n.name), n.overrides));
        break;
      }
  } catch (const std::exception& e) {
    std::cerr << "snake_launch: summary: " << e.what() << std::endl;
    cp = control::ControllerParams{};
  }
  summary.strategy = control::to_string(cp.strategy);
  summary.absition_frame = control::to_string(cp.absition_frame);
  summary.lateral_thresholds = {control::threshold_lower(cp.lateral), control::threshold_upper(cp.lateral)};
  summary.dorsal_thresholds = {control::threshold_lower(cp.dorsal), control::threshold_upper(cp.dorsal)};
}

void write_obstacles_csv(const LaunchSpec& spec, const std::filesystem::path& file) {
  std::ofstream obstacles(file);
  obstacles << "x,y,radius,sx,sy,yaw,z,sz\n";
  for (const auto& n : spec.nodes) {
    if (n.executable != "snake_sim") continue;
    try {
      const auto p =
          Parameters::load(sim::SimulatorComponent::declare(), n.params, node_fqn(spec.ns, n.name), n.overrides);
      const sim::SimulatorSettings settings = sim::simulator_parameter_table().read(p);
      auto world = sim::load_world_config(runtime::find_config_file(settings.world_file));
      if (settings.seed >= 0) world.seed = static_cast<std::uint64_t>(settings.seed);
      for (const auto& o : sim::place_obstacles(world))
        obstacles << o.x << "," << o.y << "," << o.radius << "," << o.sx << "," << o.sy << "," << o.yaw << "," << o.z
                  << "," << o.sz << "\n";
    } catch (const std::exception& e) {
      std::cerr << "snake_launch: obstacles for the plot: " << e.what() << std::endl;
    }
  }
}

}  // namespace snake_dc::launch
