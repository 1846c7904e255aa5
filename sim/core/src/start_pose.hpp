#pragma once
// The start pose: the world file's, or one drawn from start.seed in start.region, then the
// trial's jitter, always clear of the pegs; and placing the robot's root there. Internal to the
// simulator core.

#include <dart/dynamics/BodyNode.hpp>

#include <random>
#include <vector>

#include "snake_dc/sim/world_config.hpp"

namespace snake_dc::sim::detail {

/// The pose to start from. Random draws come from the world's start seed; the jitter (std in m,
/// heading 2x that in rad) from `noise`, redrawn until clear of the pegs, as an experimenter
/// would re-place the robot. Throws SimulatorError when no pose is clear.
StartPose choose_start_pose(const WorldConfig& world, const std::vector<Obstacle>& obstacles, double body_length,
                            double pose_jitter, std::mt19937_64& noise);

/// Puts the chain's root at the pose, head at (x, y) and the body straight behind it: a planar
/// root joint on the ground, or a free one above the rocks (`drop_height`, m) in 3D.
void place_root(dart::dynamics::BodyNode* root, bool planar, const StartPose& pose, double drop_height);

}  // namespace snake_dc::sim::detail
