// The simulator's world as ROS messages: ground truth, /tf and the obstacle markers, against
// values written by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "snake_dc/sim/scene_messages.hpp"

using namespace snake_dc::sim;

namespace {

BodyTruth two_links() {
  BodyTruth t;
  t.link_positions = {{0.1, 0.2, 0.03}, {-0.1, 0.25, 0.04}};
  const double h = std::sqrt(0.5);
  t.link_orientations = {{0, 0, 0, 1}, {0, 0, h, h}};  // identity; 90 degrees about z
  t.geometric_center = {0.0, 0.225, 0.035};
  t.center_velocity = {0.01, -0.02, 0.0};
  t.contact_count = 3;
  return t;
}

}  // namespace

TEST(SceneMessages, GroundTruthCarriesEveryLinkPoseStampedAtTheSimTime) {
  const auto m = body_state_message(two_links(), 12.345678901);
  EXPECT_EQ(m.header().frame_id(), "world");
  EXPECT_EQ(m.header().stamp().sec(), 12);
  EXPECT_EQ(m.header().stamp().nanosec(), 345678901u);
  ASSERT_EQ(m.link_poses().size(), 2u);
  EXPECT_EQ(m.link_poses()[1].position().x(), -0.1);
  EXPECT_EQ(m.link_poses()[1].position().z(), 0.04);
  EXPECT_EQ(m.link_poses()[1].orientation().z(), std::sqrt(0.5));
  EXPECT_EQ(m.link_poses()[0].orientation().w(), 1.0);
  EXPECT_EQ(m.geometric_center().y(), 0.225);
  EXPECT_EQ(m.center_velocity().y(), -0.02);
  EXPECT_EQ(m.contact_count(), 3u);
}

TEST(SceneMessages, TfIsWorldToEachLinkByItsUrdfName) {
  const auto body = body_state_message(two_links(), 1.5);
  const auto tf = link_transforms(body);
  ASSERT_EQ(tf.transforms().size(), 2u);
  EXPECT_EQ(tf.transforms()[0].child_frame_id(), "link_00");
  EXPECT_EQ(tf.transforms()[1].child_frame_id(), "link_01");
  EXPECT_EQ(tf.transforms()[1].header().frame_id(), "world");
  EXPECT_EQ(tf.transforms()[1].header().stamp().sec(), 1);
  EXPECT_EQ(tf.transforms()[1].header().stamp().nanosec(), 500000000u);
  EXPECT_EQ(tf.transforms()[1].transform().translation().y(), 0.25);
  EXPECT_EQ(tf.transforms()[1].transform().rotation().w(), std::sqrt(0.5));
}

TEST(SceneMessages, PegsAreCylindersStandingOnTheGroundAndRocksAreTurnedBoxes) {
  WorldConfig pegs;
  pegs.terrain = Terrain::kPegArray;
  pegs.pegs.height = 0.3;
  Obstacle peg;
  peg.x = 1.0;
  peg.y = -2.0;
  peg.radius = 0.05;
  const auto a = obstacle_markers({peg, peg}, pegs);
  ASSERT_EQ(a.markers().size(), 2u);
  const auto& m = a.markers()[1];
  EXPECT_EQ(m.id(), 1);
  EXPECT_EQ(m.ns(), "pegs");
  EXPECT_EQ(m.type(), visualization_msgs::msg::Marker_Constants::CYLINDER);
  EXPECT_EQ(m.pose().position().x(), 1.0);
  EXPECT_DOUBLE_EQ(m.pose().position().z(), 0.15);  // half its height: it stands on the ground
  EXPECT_DOUBLE_EQ(m.scale().x(), 0.1);
  EXPECT_DOUBLE_EQ(m.scale().z(), 0.3);

  WorldConfig rocks;
  rocks.terrain = Terrain::kRockPile;
  Obstacle rock;
  rock.z = 0.02;
  rock.yaw = M_PI / 2;
  rock.sx = 0.2;
  rock.sy = 0.1;
  rock.sz = 0.05;
  const auto b = obstacle_markers({rock}, rocks);
  ASSERT_EQ(b.markers().size(), 1u);
  const auto& r = b.markers()[0];
  EXPECT_EQ(r.ns(), "rocks");
  EXPECT_EQ(r.type(), visualization_msgs::msg::Marker_Constants::CUBE);
  EXPECT_DOUBLE_EQ(r.pose().position().z(), 0.02);
  EXPECT_NEAR(r.pose().orientation().z(), std::sqrt(0.5), 1e-15);  // yaw 90 degrees
  EXPECT_NEAR(r.pose().orientation().w(), std::sqrt(0.5), 1e-15);
  EXPECT_DOUBLE_EQ(r.scale().x(), 0.2);
  EXPECT_DOUBLE_EQ(r.scale().z(), 0.05);
}
