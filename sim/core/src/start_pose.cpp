#include "start_pose.hpp"

#include <dart/dynamics/FreeJoint.hpp>
#include <dart/dynamics/PlanarJoint.hpp>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <string>

#include "robot_assembly.hpp"
#include "snake_dc/sim/snake_simulator.hpp"

namespace snake_dc::sim::detail {
namespace {

namespace dd = dart::dynamics;

double segment_distance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (a + t * ab - p).norm();
}

/// Whether the straight body from the pose keeps its clearance from every peg; `why` says which not.
bool clear_of_pegs(const StartPose& p, const std::vector<Obstacle>& obstacles, double body_length, std::string* why) {
  const Eigen::Vector2d head(p.x, p.y);
  const Eigen::Vector2d tail = head - body_length * Eigen::Vector2d(std::cos(p.heading), std::sin(p.heading));
  for (const auto& o : obstacles) {
    if (o.radius <= 0) continue;
    const double d = segment_distance(Eigen::Vector2d(o.x, o.y), head, tail) - o.radius - kBodyRadius;
    if (d < p.clearance) {
      if (why)
        *why = "start pose (x " + std::to_string(p.x) + ", y " + std::to_string(p.y) + ", heading " +
               std::to_string(p.heading) + ") intersects the peg at (" + std::to_string(o.x) + ", " +
               std::to_string(o.y) + "): clearance " + std::to_string(d) + " m < " + std::to_string(p.clearance) + " m";
      return false;
    }
  }
  return true;
}

}  // namespace

StartPose choose_start_pose(const WorldConfig& world, const std::vector<Obstacle>& obstacles, double body_length,
                            double pose_jitter, std::mt19937_64& noise) {
  StartPose start = world.start;
  std::mt19937_64 pose_rng((world.start.seed != 0 ? world.start.seed : world.seed) * 104729 + 11);
  if (start.random) {
    std::uniform_real_distribution<double> ux(start.start_region.x_min, start.start_region.x_max),
        uy(start.start_region.y_min, start.start_region.y_max), uh(-M_PI, M_PI);
    bool found = false;
    for (int tries = 0; tries < 2000 && !found; ++tries) {
      start.x = ux(pose_rng);
      start.y = uy(pose_rng);
      start.heading = uh(pose_rng);
      found = clear_of_pegs(start, obstacles, body_length, nullptr);
    }
    if (!found)
      throw SimulatorError("no start pose clear of the pegs in start.region after 2000 draws (seed " +
                           std::to_string(world.seed) + ")");
  }
  if (pose_jitter > 0) {
    std::normal_distribution<double> j(0.0, pose_jitter);
    const StartPose drawn = start;
    for (int tries = 0; tries < 100; ++tries) {
      start = drawn;
      start.x += j(noise);
      start.y += j(noise);
      start.heading += 2.0 * j(noise);  // 1 cm of jitter ~ 0.02 rad
      if (clear_of_pegs(start, obstacles, body_length, nullptr)) break;
    }
  }
  std::string why;
  if (!clear_of_pegs(start, obstacles, body_length, &why)) throw SimulatorError(why);
  return start;
}

void place_root(dd::BodyNode* root_body, bool planar, const StartPose& pose, double drop_height) {
  const double yaw = pose.heading + M_PI;  // body x points to the tail
  if (planar) {
    auto* root = root_body->changeParentJointType<dd::PlanarJoint>();
    root->setName("root");
    root->setXYPlane();
    Eigen::Isometry3d lift = Eigen::Isometry3d::Identity();
    lift.translation().z() = kBodyRadius;
    root->setTransformFromParentBodyNode(lift);
    root->setPositions(Eigen::Vector3d(pose.x, pose.y, yaw));
  } else {
    auto* root = dynamic_cast<dd::FreeJoint*>(root_body->getParentJoint());
    if (root == nullptr) root = root_body->changeParentJointType<dd::FreeJoint>();
    root->setName("root");
    Eigen::Isometry3d tf = Eigen::Isometry3d::Identity();
    tf.translation() = Eigen::Vector3d(pose.x, pose.y, drop_height);
    tf.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    root->setPositions(dd::FreeJoint::convertToPositions(tf));
  }
}

}  // namespace snake_dc::sim::detail
