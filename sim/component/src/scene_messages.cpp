#include "snake_dc/sim/scene_messages.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>

#include "snake_dc/runtime/time_conversions.hpp"

namespace snake_dc::sim {

using runtime::from_ns;

snake_msgs::msg::BodyState body_state_message(const BodyTruth& truth, double time_s) {
  snake_msgs::msg::BodyState msg;
  msg.header().stamp(from_ns(static_cast<std::int64_t>(std::llround(time_s * 1e9))));
  msg.header().frame_id("world");
  for (std::size_t i = 0; i < truth.link_positions.size(); ++i) {
    geometry_msgs::msg::Pose pose;
    pose.position().x(truth.link_positions[i].x());
    pose.position().y(truth.link_positions[i].y());
    pose.position().z(truth.link_positions[i].z());
    pose.orientation().x(truth.link_orientations[i][0]);
    pose.orientation().y(truth.link_orientations[i][1]);
    pose.orientation().z(truth.link_orientations[i][2]);
    pose.orientation().w(truth.link_orientations[i][3]);
    msg.link_poses().push_back(pose);
  }
  msg.geometric_center().x(truth.geometric_center.x());
  msg.geometric_center().y(truth.geometric_center.y());
  msg.geometric_center().z(truth.geometric_center.z());
  msg.center_velocity().x(truth.center_velocity.x());
  msg.center_velocity().y(truth.center_velocity.y());
  msg.center_velocity().z(truth.center_velocity.z());
  msg.contact_count(static_cast<std::uint32_t>(truth.contact_count));
  return msg;
}

tf2_msgs::msg::TFMessage link_transforms(const snake_msgs::msg::BodyState& msg) {
  tf2_msgs::msg::TFMessage tf;
  for (std::size_t i = 0; i < msg.link_poses().size(); ++i) {
    geometry_msgs::msg::TransformStamped t;
    t.header(msg.header());
    char name[32];  // room for any size_t: "link_" and up to 20 digits
    std::snprintf(name, sizeof name, "link_%02zu", i);
    t.child_frame_id(name);
    const auto& p = msg.link_poses()[i];
    t.transform().translation().x(p.position().x());
    t.transform().translation().y(p.position().y());
    t.transform().translation().z(p.position().z());
    t.transform().rotation(p.orientation());
    tf.transforms().push_back(t);
  }
  return tf;
}

visualization_msgs::msg::MarkerArray obstacle_markers(const std::vector<Obstacle>& obstacles,
                                                      const WorldConfig& world) {
  visualization_msgs::msg::MarkerArray markers;
  const bool pegs = world.terrain == Terrain::kPegArray;
  int id = 0;
  for (const auto& o : obstacles) {
    visualization_msgs::msg::Marker m;
    m.header().frame_id("world");
    m.ns(pegs ? "pegs" : "rocks");
    m.id(id++);
    m.type(pegs ? visualization_msgs::msg::Marker_Constants::CYLINDER
                : visualization_msgs::msg::Marker_Constants::CUBE);
    m.action(visualization_msgs::msg::Marker_Constants::ADD);
    m.pose().position().x(o.x);
    m.pose().position().y(o.y);
    m.pose().position().z(pegs ? world.pegs.height / 2 : o.z);
    const Eigen::Quaterniond q = Eigen::AngleAxisd(o.yaw, Eigen::Vector3d::UnitZ()) *
                                 Eigen::AngleAxisd(o.pitch, Eigen::Vector3d::UnitY()) *
                                 Eigen::AngleAxisd(o.roll, Eigen::Vector3d::UnitX());
    m.pose().orientation().x(q.x());
    m.pose().orientation().y(q.y());
    m.pose().orientation().z(q.z());
    m.pose().orientation().w(q.w());
    m.scale().x(pegs ? 2 * o.radius : o.sx);
    m.scale().y(pegs ? 2 * o.radius : o.sy);
    m.scale().z(pegs ? world.pegs.height : o.sz);
    m.color().r(0.55f);
    m.color().g(0.55f);
    m.color().b(0.6f);
    m.color().a(1.0f);
    markers.markers().push_back(m);
  }
  return markers;
}

}  // namespace snake_dc::sim
