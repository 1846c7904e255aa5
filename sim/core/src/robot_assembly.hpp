#pragma once
// The SEA snake as a DART chain: the URDF loaded, each body's collision capsule with the skin's
// friction, and each revolute joint a simulated module (planar worlds weld the dorsal joints).
// Internal to the simulator core.

#include <dart/dynamics/BodyNode.hpp>
#include <dart/dynamics/Skeleton.hpp>

#include <string>
#include <vector>

#include "simulated_module.hpp"
#include "snake_dc/sim/world_config.hpp"

namespace snake_dc::sim::detail {

/// Body radius, m (the URDF's cylinders).
constexpr double kBodyRadius = 0.0255;

struct RobotAssembly {
  dart::dynamics::SkeletonPtr snake;
  std::vector<dart::dynamics::BodyNode*> bodies;  ///< head first
  std::vector<double> body_lengths;               ///< m
  std::vector<SimulatedModule> modules;           ///< one per non-root joint, head to tail
  double length() const;                          ///< sum of body_lengths, m
};

/// Loads `urdf` and prepares it for `world` (planar or 3D); modules start holding with
/// `torque_limit` (N·m). Throws SimulatorError for a model that cannot be used.
RobotAssembly assemble_robot(const std::string& urdf, const WorldConfig& world, bool planar, double torque_limit);

}  // namespace snake_dc::sim::detail
