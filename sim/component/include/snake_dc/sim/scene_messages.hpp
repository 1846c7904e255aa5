#pragma once
/// What the simulator shows of its world, as ROS messages: the body's ground truth
/// (snake_msgs/BodyState), the same link poses as /tf (world -> link_NN, the URDF's names), and
/// the obstacle field as RViz and Foxglove draw it (a cylinder per peg, a box per rock).

#include <vector>

#include "snake_dc/sim/snake_simulator.hpp"
#include "snake_dc/sim/world_config.hpp"
#include "snake_msgs/msg/BodyState.h"
#include "tf2_msgs/msg/TFMessage.h"
#include "visualization_msgs/msg/MarkerArray.h"

namespace snake_dc::sim {

/// The body's ground truth at sim time `time_s` (s), in frame "world".
snake_msgs::msg::BodyState body_state_message(const BodyTruth& truth, double time_s);

/// world -> link_NN for each link pose of `body`, stamped as it is.
tf2_msgs::msg::TFMessage link_transforms(const snake_msgs::msg::BodyState& body);

/// One marker per obstacle in frame "world" (pegs: cylinders of the world's peg height).
visualization_msgs::msg::MarkerArray obstacle_markers(const std::vector<Obstacle>& obstacles, const WorldConfig& world);

}  // namespace snake_dc::sim
