#pragma once
/// Closest-point geometry of the 3D contact model: a capsule (a segment swept by a radius) against
/// the ground plane, an oriented box, a vertical cylinder (a peg) and another capsule. Pure Eigen, no DART: a capsule
/// touches a plane or a box face with its two end spheres, an edge with its deepest point, another capsule at one
/// point.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>

namespace snake_dc::sim {

/// One contact: where the two surfaces touch and how deep they overlap.
struct ContactPoint {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();    ///< on the capsule's surface, world, m
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  ///< unit, from the other body towards the capsule
  double depth = 0.0;                                 ///< overlap, m (> 0)
};

/// A static box: centre, orientation (box frame to world) and half extents.
struct OrientedBox {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  ///< m
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d half = Eigen::Vector3d::Zero();  ///< half extents, m
};

/// A static vertical cylinder with flat caps (a peg): axis at (x, y), from z = bottom to top.
struct VerticalCylinder {
  Eigen::Vector2d axis = Eigen::Vector2d::Zero();  ///< m
  double radius = 0.0;                             ///< m
  double bottom = 0.0, top = 0.0;                  ///< m
};

/// Signed distance from `p` to `box` (negative inside) and its gradient (the outward unit normal
/// of the nearest face, or the direction from the nearest surface point when outside).
double box_signed_distance(const OrientedBox& box, const Eigen::Vector3d& p, Eigen::Vector3d* gradient = nullptr);

/// The sphere at `centre` of `radius` against the plane z = 0 (ground below): a contact when it dips under.
std::optional<ContactPoint> sphere_ground_contact(const Eigen::Vector3d& centre, double radius);

/// Where the capsule a-b of `radius` touches `box`: its end spheres (a capsule on a face rests
/// on both), or, when a point between them is deeper than both ends (an edge or corner under the
/// middle; the signed distance is convex along the axis), that point alone. Returns how many of
/// `out` it filled (0-2); `feature[k]` says which: 0 end a, 1 end b, 2 the point between.
int capsule_box_contacts(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius, const OrientedBox& box,
                         ContactPoint out[2], int feature[2]);

/// Signed distance from `p` to `cylinder` (negative inside) and its gradient (outward normal of
/// the nearest of side and caps inside; from the nearest surface point outside).
double cylinder_signed_distance(const VerticalCylinder& cylinder, const Eigen::Vector3d& p,
                                Eigen::Vector3d* gradient = nullptr);

/// The capsule a-b against `cylinder` as capsule_box_contacts does it: end spheres on the side or
/// the top, or the point between them over the top's rim.
int capsule_cylinder_contacts(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius,
                              const VerticalCylinder& cylinder, ContactPoint out[2], int feature[2]);

/// Closest points of segments p0-p1 and q0-q1: parameters s, t in [0, 1] (Ericson, Real-Time
/// Collision Detection, 5.1.9).
void closest_segment_parameters(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& q0,
                                const Eigen::Vector3d& q1, double& s, double& t);

/// Capsule p0-p1 against capsule q0-q1 (same radius): the contact on the first one (normal from
/// the second towards the first), when their axes are closer than twice `radius`.
std::optional<ContactPoint> capsule_capsule_contact(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                                                    const Eigen::Vector3d& q0, const Eigen::Vector3d& q1,
                                                    double radius);

}  // namespace snake_dc::sim
