// The 3D contact model's geometry against closed forms.
#include <gtest/gtest.h>

#include <cmath>

#include "snake_dc/sim/contact_geometry.hpp"

using namespace snake_dc::sim;
using Eigen::Vector3d;

namespace {

OrientedBox unit_box(double yaw = 0.0) {
  OrientedBox b;
  b.centre = Vector3d(1, 2, 0.5);
  b.rotation = Eigen::AngleAxisd(yaw, Vector3d::UnitZ()).toRotationMatrix();
  b.half = Vector3d(0.5, 0.25, 0.5);
  return b;
}

void expect_near(const Vector3d& a, const Vector3d& b, double tol = 1e-9) {
  EXPECT_NEAR((a - b).norm(), 0.0, tol) << a.transpose() << " vs " << b.transpose();
}

}  // namespace

TEST(ContactGeometry, BoxSignedDistanceOutsideOnAnEdgeAndInside) {
  const OrientedBox b = unit_box();
  Vector3d n;
  EXPECT_NEAR(box_signed_distance(b, Vector3d(1, 2, 1.3), &n), 0.3, 1e-12);  // above the top face
  expect_near(n, Vector3d::UnitZ());
  EXPECT_NEAR(box_signed_distance(b, Vector3d(1.5 + 0.3, 2.25 + 0.4, 0.5), &n), 0.5, 1e-12);  // off an edge: 3-4-5
  expect_near(n, Vector3d(0.6, 0.8, 0));
  EXPECT_NEAR(box_signed_distance(b, Vector3d(1, 2.2, 0.5), &n), -0.05, 1e-12);  // inside, 5 cm from the +y face
  expect_near(n, Vector3d::UnitY());
}

TEST(ContactGeometry, BoxSignedDistanceFollowsTheBoxRotation) {
  const OrientedBox b = unit_box(M_PI / 2);  // its x half extent now along world y
  Vector3d n;
  EXPECT_NEAR(box_signed_distance(b, Vector3d(1, 2 + 0.5 + 0.1, 0.5), &n), 0.1, 1e-12);
  expect_near(n, Vector3d::UnitY());
  EXPECT_NEAR(box_signed_distance(b, Vector3d(1 + 0.25 + 0.1, 2, 0.5), &n), 0.1, 1e-12);
  expect_near(n, Vector3d::UnitX());
}

TEST(ContactGeometry, SphereOnTheGroundTouchesOnlyBelowItsRadius) {
  EXPECT_FALSE(sphere_ground_contact(Vector3d(0, 0, 0.03), 0.03));
  const auto c = sphere_ground_contact(Vector3d(1, 2, 0.025), 0.03);
  ASSERT_TRUE(c);
  EXPECT_NEAR(c->depth, 0.005, 1e-15);
  expect_near(c->point, Vector3d(1, 2, -0.005));
  expect_near(c->normal, Vector3d::UnitZ());
}

TEST(ContactGeometry, CapsuleOnABoxFaceRestsOnItsEndSpheres) {
  const OrientedBox b = unit_box();
  ContactPoint c[2];
  int which[2];
  // Tilted above the top face (z = 1): only the low end (z = 1.02, radius 0.03) is 1 cm deep.
  ASSERT_EQ(capsule_box_contacts(Vector3d(1.0, 2.0, 1.10), Vector3d(1.1, 2.0, 1.02), 0.03, b, c, which), 1);
  EXPECT_EQ(which[0], 1);
  EXPECT_NEAR(c[0].depth, 0.01, 1e-12);
  expect_near(c[0].normal, Vector3d::UnitZ());
  expect_near(c[0].point, Vector3d(1.1, 2.0, 0.99));
  // Lying on the top face: both ends, equally deep.
  ASSERT_EQ(capsule_box_contacts(Vector3d(0.9, 2, 1.02), Vector3d(1.1, 2, 1.02), 0.03, b, c, which), 2);
  EXPECT_EQ(which[0], 0);
  EXPECT_EQ(which[1], 1);
  for (int k = 0; k < 2; ++k) {
    EXPECT_NEAR(c[k].depth, 0.01, 1e-12);
    expect_near(c[k].normal, Vector3d::UnitZ());
  }
  expect_near(c[1].point, Vector3d(1.1, 2, 0.99));
  // Standing beside the +x face, 2 cm clear of it with a 3 cm radius; 4 cm clear: no contact.
  ASSERT_EQ(capsule_box_contacts(Vector3d(1.52, 2, 0.2), Vector3d(1.52, 2, 0.8), 0.03, b, c, which), 2);
  EXPECT_NEAR(c[0].depth, 0.01, 1e-12);
  expect_near(c[1].normal, Vector3d::UnitX());
  EXPECT_EQ(capsule_box_contacts(Vector3d(1.54, 2, 0.2), Vector3d(1.54, 2, 0.8), 0.03, b, c, which), 0);
}

TEST(ContactGeometry, CapsuleOverABoxEdgeTouchesAtItsDeepestPointAlone) {
  // Axis (1.4, 2, 1.06) -> (1.6, 2, 0.96) passes the top +x edge (x = 1.5, z = 1) at
  // |(0.1, 0, -0.06) x (2, 0, -1)| / sqrt(5) = 0.02 / sqrt(5), along (1, 0, 2) / sqrt(5); both
  // ends are farther (6 and 10 cm).
  const OrientedBox b = unit_box();
  ContactPoint c[2];
  int which[2];
  ASSERT_EQ(capsule_box_contacts(Vector3d(1.4, 2, 1.06), Vector3d(1.6, 2, 0.96), 0.03, b, c, which), 1);
  EXPECT_EQ(which[0], 2);
  EXPECT_NEAR(c[0].depth, 0.03 - 0.02 / std::sqrt(5.0), 1e-9);
  // The point is found by a golden-section search (24 steps of this 22 cm axis: ~2 um), the
  // normal to that: the depth is exact to second order.
  expect_near(c[0].normal, Vector3d(1, 0, 2) / std::sqrt(5.0), 1e-4);
}

TEST(ContactGeometry, CapsuleWithItsAxisInsideABoxPushesOutOfTheNearestFace) {
  const OrientedBox b = unit_box();
  ContactPoint c[2];
  int which[2];
  ASSERT_EQ(capsule_box_contacts(Vector3d(0.8, 2.2, 0.5), Vector3d(1.2, 2.2, 0.5), 0.03, b, c, which), 2);
  EXPECT_NEAR(c[0].depth, 0.03 + 0.05, 1e-12);  // radius + 5 cm to the +y face
  expect_near(c[0].normal, Vector3d::UnitY());
}

TEST(ContactGeometry, ClosestSegmentParametersCrossedParallelAndDegenerate) {
  double s = -1, t = -1;
  closest_segment_parameters(Vector3d(-1, 0, 0), Vector3d(1, 0, 0), Vector3d(0.5, -1, 1), Vector3d(0.5, 1, 1), s, t);
  EXPECT_NEAR(s, 0.75, 1e-12);
  EXPECT_NEAR(t, 0.5, 1e-12);
  closest_segment_parameters(Vector3d(0, 0, 0), Vector3d(1, 0, 0), Vector3d(2, 1, 0), Vector3d(3, 1, 0), s, t);
  EXPECT_NEAR(s, 1.0, 1e-12);  // parallel, disjoint: the near ends
  EXPECT_NEAR(t, 0.0, 1e-12);
  closest_segment_parameters(Vector3d(0, 0, 0), Vector3d(0, 0, 0), Vector3d(-1, 1, 0), Vector3d(1, 1, 0), s, t);
  EXPECT_NEAR(t, 0.5, 1e-12);  // a point against a segment
}

TEST(ContactGeometry, CapsulesTouchWhenTheirAxesAreCloserThanTwoRadii) {
  const auto c =
      capsule_capsule_contact(Vector3d(-1, 0, 0.05), Vector3d(1, 0, 0.05), Vector3d(0, -1, 0), Vector3d(0, 1, 0), 0.03);
  ASSERT_TRUE(c);
  EXPECT_NEAR(c->depth, 0.01, 1e-12);
  expect_near(c->normal, Vector3d::UnitZ());
  expect_near(c->point, Vector3d(0, 0, 0.02));
  EXPECT_FALSE(capsule_capsule_contact(Vector3d(-1, 0, 0.07), Vector3d(1, 0, 0.07), Vector3d(0, -1, 0),
                                       Vector3d(0, 1, 0), 0.03));
}

namespace {

/// A peg of radius 2 cm, 15 cm tall, its axis at (1, 2).
VerticalCylinder peg() {
  VerticalCylinder c;
  c.axis = Eigen::Vector2d(1, 2);
  c.radius = 0.02;
  c.bottom = 0.0;
  c.top = 0.15;
  return c;
}

}  // namespace

TEST(ContactGeometry, CylinderSignedDistanceBesideAboveOverTheRimAndInside) {
  const VerticalCylinder c = peg();
  Vector3d n;
  // Beside: 5 cm from the axis along (3, 4) / 5, at mid height: 3 cm from the side.
  EXPECT_NEAR(cylinder_signed_distance(c, Vector3d(1.03, 2.04, 0.07), &n), 0.03, 1e-12);
  expect_near(n, Vector3d(0.6, 0.8, 0));
  // Above the top, over the axis: straight up.
  EXPECT_NEAR(cylinder_signed_distance(c, Vector3d(1.0, 2.0, 0.2), &n), 0.05, 1e-12);
  expect_near(n, Vector3d::UnitZ());
  // Over the rim: 3 cm out past the side and 4 cm above the top: 5 cm along (3, 0, 4) / 5.
  EXPECT_NEAR(cylinder_signed_distance(c, Vector3d(1.05, 2.0, 0.19), &n), 0.05, 1e-12);
  expect_near(n, Vector3d(0.6, 0, 0.8));
  // Inside near the side (0.5 cm in) and inside near the top (1 cm under it, on the axis).
  EXPECT_NEAR(cylinder_signed_distance(c, Vector3d(1.0, 2.015, 0.07), &n), -0.005, 1e-12);
  expect_near(n, Vector3d::UnitY());
  EXPECT_NEAR(cylinder_signed_distance(c, Vector3d(1.0, 2.0, 0.14), &n), -0.01, 1e-12);
  expect_near(n, Vector3d::UnitZ());
}

TEST(ContactGeometry, CapsuleAgainstAPegSideTouchesWithTheEndsOrTheDeepestPoint) {
  const VerticalCylinder c = peg();
  ContactPoint out[2];
  int which[2];
  // A horizontal capsule (radius 2.55 cm) crossing in front of the peg at y = 2.04, 1 cm past
  // touching distance (2 + 2.55 = 4.55 cm): its middle is the deepest point, 0.55 cm deep, the
  // normal straight away from the axis; both ends (x = 0.9, 1.1) are far.
  ASSERT_EQ(capsule_cylinder_contacts(Vector3d(0.9, 2.04, 0.03), Vector3d(1.1, 2.04, 0.03), 0.0255, c, out, which), 1);
  EXPECT_EQ(which[0], 2);
  EXPECT_NEAR(out[0].depth, 0.0255 + 0.02 - 0.04, 1e-9);
  // The point is a golden-section search's (24 steps of 20 cm: ~2 um), the normal follows it.
  expect_near(out[0].normal, Vector3d::UnitY(), 1e-4);
  expect_near(out[0].point, Vector3d(1.0, 2.04 - 0.0255, 0.03), 1e-5);
  // Standing upright beside it (a link on end), 4 cm from the axis: both end spheres on the side.
  ASSERT_EQ(capsule_cylinder_contacts(Vector3d(1.04, 2, 0.03), Vector3d(1.04, 2, 0.09), 0.0255, c, out, which), 2);
  for (int k = 0; k < 2; ++k) {
    EXPECT_NEAR(out[k].depth, 0.0055, 1e-12);
    expect_near(out[k].normal, Vector3d::UnitX());
  }
  // Farther than the two radii: nothing.
  EXPECT_EQ(capsule_cylinder_contacts(Vector3d(0.9, 2.05, 0.03), Vector3d(1.1, 2.05, 0.03), 0.0255, c, out, which), 0);
}

TEST(ContactGeometry, CapsuleLyingAcrossAPegTopRestsOnItAtOnePoint) {
  // Over the top (z = 0.15), its axis 2 cm above it: the deepest point is over the top face,
  // 0.55 cm deep, pushing straight up (a capsule bridging the top touches the flat face along a
  // segment; the model takes its deepest point, the middle here).
  const VerticalCylinder c = peg();
  ContactPoint out[2];
  int which[2];
  ASSERT_EQ(capsule_cylinder_contacts(Vector3d(0.9, 2, 0.17), Vector3d(1.1, 2, 0.17), 0.0255, c, out, which), 1);
  EXPECT_NEAR(out[0].depth, 0.0055, 1e-9);
  expect_near(out[0].normal, Vector3d::UnitZ(), 1e-9);
  // Over the rim, the axis end at (1.035, 2, 0.165): 1.5 cm out and 1.5 cm up from the rim.
  ASSERT_EQ(capsule_cylinder_contacts(Vector3d(1.035, 2, 0.165), Vector3d(1.235, 2, 0.165), 0.0255, c, out, which), 1);
  EXPECT_EQ(which[0], 0);
  EXPECT_NEAR(out[0].depth, 0.0255 - 0.015 * std::sqrt(2.0), 1e-12);
  expect_near(out[0].normal, Vector3d(1, 0, 1) / std::sqrt(2.0));
}
