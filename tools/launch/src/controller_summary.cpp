#include "snake_dc/launch/controller_summary.hpp"

#include <iostream>

#include "snake_dc/controller/controller_component.hpp"
#include "snake_dc/runtime/ros_names.hpp"

namespace snake_dc::launch {

using runtime::node_fqn;
using runtime::Parameters;

void summarize_controller(const LaunchSpec& spec, RunSummary& summary) {
  controller::ControllerParams cp;
  try {
    for (const auto& n : spec.nodes)
      if (n.executable == "snake_controller") {
        cp = controller::controller_params_from(Parameters::load(controller::declare_controller_parameters(), n.params,
                                                                 node_fqn(spec.ns, n.name), n.overrides));
        break;
      }
  } catch (const std::exception& e) {
    std::cerr << "snake_launch: summary: " << e.what() << std::endl;
    cp = controller::ControllerParams{};
  }
  summary.strategy = controller::to_string(cp.strategy);
  summary.absition_frame = controller::to_string(cp.absition_frame);
  summary.lateral_thresholds = {controller::threshold_lower(cp.lateral), controller::threshold_upper(cp.lateral)};
  summary.dorsal_thresholds = {controller::threshold_lower(cp.dorsal), controller::threshold_upper(cp.dorsal)};
}

}  // namespace snake_dc::launch
