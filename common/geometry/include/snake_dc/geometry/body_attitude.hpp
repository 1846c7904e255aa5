#pragma once
/// How a snake body lies, from its links' poses (ground truth or an estimate): each link's roll
/// about its long (x) axis and the body's heading. One definition for the run folders, the
/// experiments and the gait tests. Quaternions are (x, y, z, w); the world's z is up.

#include <Eigen/Core>
#include <vector>

namespace snake_dc::geometry {

/// The link's lateral (y) axis' rise out of the ground plane, asin(R21), rad in [-pi/2, pi/2].
double link_roll(const Eigen::Vector4d& q);

/// The link's rotation about its long axis, atan2(R21, R22), rad in (-pi, pi]: continuous through
/// a whole roll, so its unwrapped change counts rolls.
double link_twist(const Eigen::Vector4d& q);

/// The body's heading, rad: the major principal axis of the links' ground positions (the planar
/// virtual chassis, Rollinson and Choset), pointing from the tail half toward the head.
double body_heading(const std::vector<Eigen::Vector3d>& link_positions);

/// The step from `previous` to `now` of an angle, wrapped into (-pi, pi] (for unwrapping).
double angle_step(double previous, double now);

}  // namespace snake_dc::geometry
