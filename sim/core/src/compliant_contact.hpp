#pragma once
// The 3D worlds' contacts outside DART's constraint solver: each capsule against the ground plane
// (one point per end sphere), against the static obstacles near it, rock boxes and peg cylinders
// (its end spheres on a face or a peg's side, its deepest point over an edge or a peg's rim;
// obstacles are found through a grid built once and never test each other) and against its
// non-adjacent neighbours. The normal force is a spring-damper on the overlap (compliant point
// contact, as Drake's and MuJoCo's soft contacts); friction on ground and rocks is the planar
// worlds' stiction anchor in 3D: a tangential spring per contact that stretches with the slip of
// the body's contact point and slides when it would exceed mu N, so a push below mu N holds and
// one above slides. Anisotropic as the skin: mu_axial along the body, mu_lateral across it.
// Internal to the simulator core.

#include <dart/dynamics/BodyNode.hpp>

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

#include "snake_dc/sim/contact_geometry.hpp"
#include "snake_dc/sim/world_config.hpp"

namespace snake_dc::sim::detail {

struct CompliantContactParams {
  double stiffness = 0;         ///< normal spring, N/m per contact
  double damping = 0;           ///< normal damper, N·s/m per contact
  double anchor_stiffness = 0;  ///< tangential (stiction) spring, N/m
  double anchor_damping = 0;    ///< tangential damper, N·s/m
  double mu_axial = 0;          ///< the skin along the body (ground_friction)
  double mu_lateral = 0;        ///< the skin across the body (lateral_friction)
  double mu_obstacle = 0;  ///< rocks' and pegs' coefficient: the smaller of it and the skin's applies per direction
};

class CompliantContacts {
 public:
  /// `bodies` head to tail, each a capsule of kBodyRadius along its x axis over [0, length];
  /// `obstacles`: pegs (radius > 0, standing on the ground up to 2 z) and rock boxes.
  CompliantContacts(std::vector<dart::dynamics::BodyNode*> bodies, std::vector<double> lengths,
                    const std::vector<Obstacle>& obstacles, const CompliantContactParams& params);

  /// Finds this step's contacts and adds their forces to the bodies (after clearExternalForces).
  void apply(double dt);

  std::size_t count() const { return contacts_.size(); }
  std::size_t self_count() const;
  /// "body <-> other" per contact of the last apply() (other: ground, rock_<i>, peg_<i> or a body).
  std::vector<std::string> pairs() const;

 private:
  /// What a capsule touches: the ground under end 0 or 1, obstacle i (index 3 i + the
  /// capsule_box_contacts / capsule_cylinder_contacts feature), or body j.
  struct Feature {
    enum Kind { kGround, kObstacle, kBody } kind;
    int index;
    bool operator==(const Feature& o) const { return kind == o.kind && index == o.index; }
  };
  struct Contact {
    int body;
    Feature other;
    Eigen::Vector3d stretch;  ///< the stiction spring's stretch, world, m (ground and obstacles)
  };

  void segment(int body, Eigen::Vector3d& a, Eigen::Vector3d& b) const;
  void add_static_contact(int body, Feature other, const ContactPoint& c, double mu_axial, double mu_lateral, double dt,
                          std::vector<Contact>& next);
  void add_self_contact(int body, int other, const ContactPoint& c, std::vector<Contact>& next);
  void obstacles_near(const Eigen::Vector3d& a, const Eigen::Vector3d& b, std::vector<int>& out);
  /// The capsule a-b against obstacle i (see capsule_box_contacts).
  int touch_obstacle(int i, const Eigen::Vector3d& a, const Eigen::Vector3d& b, ContactPoint out[2],
                     int feature[2]) const;

  /// A rock (box) or a peg (cylinder).
  struct StaticObstacle {
    bool peg = false;
    OrientedBox box;
    VerticalCylinder cylinder;
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();  ///< m
    double reach = 0;                                  ///< bounding radius from centre, m
  };

  std::vector<dart::dynamics::BodyNode*> bodies_;
  std::vector<double> lengths_;
  std::vector<StaticObstacle> obstacles_;
  CompliantContactParams params_;
  // The obstacle grid: cells of cell_ m over [origin_, origin_ + cells_ * cell_), each the
  // obstacles whose bounding circle reaches into it.
  double cell_ = 0.25;
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
  int columns_ = 0, rows_ = 0;
  std::vector<std::vector<int>> grid_;
  std::vector<std::uint32_t> seen_;  ///< per obstacle: the query that last listed it
  std::uint32_t query_ = 0;
  std::vector<Contact> contacts_;  ///< the last apply()'s, body order
};

}  // namespace snake_dc::sim::detail
