#include "snake_dc/sim/contact_geometry.hpp"

#include <algorithm>
#include <cmath>

namespace snake_dc::sim {
namespace {

/// Golden-section steps on the segment: 0.618^24 of a 1.3 cm segment is 0.1 um.
constexpr int kSearchSteps = 24;
constexpr double kInverseGolden = 0.6180339887498949;

}  // namespace

double box_signed_distance(const OrientedBox& box, const Eigen::Vector3d& p, Eigen::Vector3d* gradient) {
  const Eigen::Vector3d q = box.rotation.transpose() * (p - box.centre);
  const Eigen::Vector3d outside = (q.cwiseAbs() - box.half).cwiseMax(0.0);
  if (outside.squaredNorm() > 0.0) {
    const Eigen::Vector3d nearest = q.cwiseMax(-box.half).cwiseMin(box.half);
    const Eigen::Vector3d d = q - nearest;
    const double distance = d.norm();
    if (gradient) *gradient = box.rotation * (d / distance);
    return distance;
  }
  // Inside: the nearest face.
  int axis = 0;
  double best = -1e300;
  for (int k = 0; k < 3; ++k) {
    const double d = std::abs(q[k]) - box.half[k];
    if (d > best) {
      best = d;
      axis = k;
    }
  }
  if (gradient) *gradient = box.rotation.col(axis) * (q[axis] < 0 ? -1.0 : 1.0);
  return best;
}

std::optional<ContactPoint> sphere_ground_contact(const Eigen::Vector3d& centre, double radius) {
  if (centre.z() >= radius) return std::nullopt;
  ContactPoint c;
  c.normal = Eigen::Vector3d::UnitZ();
  c.point = centre - radius * c.normal;
  c.depth = radius - centre.z();
  return c;
}

namespace {

/// The contacts of capsule a-b with a convex static body given by its signed distance
/// `sdf(p, gradient*)` (see capsule_box_contacts).
template <typename SignedDistance>
int capsule_convex_contacts(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius,
                            const SignedDistance& sdf, ContactPoint out[2], int feature[2]) {
  auto along = [&](double t) { return sdf(a + t * (b - a), nullptr); };
  const double at_a = along(0.0), at_b = along(1.0);
  if (std::min(at_a, at_b) >= radius + 0.5 * (b - a).norm()) return 0;  // nothing of it can reach
  double lo = 0.0, hi = 1.0;
  double x1 = hi - kInverseGolden * (hi - lo), x2 = lo + kInverseGolden * (hi - lo);
  double f1 = along(x1), f2 = along(x2);
  for (int k = 0; k < kSearchSteps; ++k) {
    if (f1 < f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - kInverseGolden * (hi - lo);
      f1 = along(x1);
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + kInverseGolden * (hi - lo);
      f2 = along(x2);
    }
  }
  const double t = 0.5 * (lo + hi), inner = along(t);
  // Deeper in the middle than at both ends by more than round-off: an edge under the capsule.
  constexpr double kEdge = 1e-7;
  if (inner < std::min(at_a, at_b) - kEdge) {
    if (inner >= radius) return 0;
    const Eigen::Vector3d centre = a + t * (b - a);
    out[0].depth = radius - inner;
    sdf(centre, &out[0].normal);
    out[0].point = centre - radius * out[0].normal;
    feature[0] = 2;
    return 1;
  }
  auto sphere = [&](const Eigen::Vector3d& centre, ContactPoint& c) {
    const double distance = sdf(centre, &c.normal);
    if (distance >= radius) return false;
    c.point = centre - radius * c.normal;
    c.depth = radius - distance;
    return true;
  };
  int n = 0;
  if (sphere(a, out[n])) feature[n++] = 0;
  if ((b - a).squaredNorm() > 0 && sphere(b, out[n])) feature[n++] = 1;
  return n;
}

}  // namespace

int capsule_box_contacts(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius, const OrientedBox& box,
                         ContactPoint out[2], int feature[2]) {
  return capsule_convex_contacts(
      a, b, radius, [&](const Eigen::Vector3d& p, Eigen::Vector3d* g) { return box_signed_distance(box, p, g); }, out,
      feature);
}

double cylinder_signed_distance(const VerticalCylinder& cylinder, const Eigen::Vector3d& p, Eigen::Vector3d* gradient) {
  const double half = 0.5 * (cylinder.top - cylinder.bottom);
  const Eigen::Vector2d radial = p.head<2>() - cylinder.axis;
  const double rho = radial.norm();
  // Away from the axis; on it, any horizontal direction (x).
  const Eigen::Vector2d out = rho > 1e-12 ? Eigen::Vector2d(radial / rho) : Eigen::Vector2d::UnitX();
  const double dz = p.z() - 0.5 * (cylinder.top + cylinder.bottom);
  const double side = rho - cylinder.radius, cap = std::abs(dz) - half;
  if (side > 0 || cap > 0) {
    const Eigen::Vector3d nearest(cylinder.axis.x() + out.x() * std::min(rho, cylinder.radius),
                                  cylinder.axis.y() + out.y() * std::min(rho, cylinder.radius),
                                  0.5 * (cylinder.top + cylinder.bottom) + std::clamp(dz, -half, half));
    const Eigen::Vector3d d = p - nearest;
    const double distance = d.norm();
    if (gradient) *gradient = d / distance;
    return distance;
  }
  // Inside: the nearer of the side and the cap.
  if (gradient)
    *gradient = side > cap ? Eigen::Vector3d(out.x(), out.y(), 0) : Eigen::Vector3d(0, 0, dz < 0 ? -1.0 : 1.0);
  return std::max(side, cap);
}

int capsule_cylinder_contacts(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius,
                              const VerticalCylinder& cylinder, ContactPoint out[2], int feature[2]) {
  return capsule_convex_contacts(
      a, b, radius,
      [&](const Eigen::Vector3d& p, Eigen::Vector3d* g) { return cylinder_signed_distance(cylinder, p, g); }, out,
      feature);
}

void closest_segment_parameters(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& q0,
                                const Eigen::Vector3d& q1, double& s, double& t) {
  const Eigen::Vector3d d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  constexpr double kTiny = 1e-18;
  if (a <= kTiny && e <= kTiny) {
    s = t = 0.0;
    return;
  }
  if (a <= kTiny) {
    s = 0.0;
    t = std::clamp(f / e, 0.0, 1.0);
    return;
  }
  const double c = d1.dot(r);
  if (e <= kTiny) {
    t = 0.0;
    s = std::clamp(-c / a, 0.0, 1.0);
    return;
  }
  const double b = d1.dot(d2), denom = a * e - b * b;
  s = denom > kTiny ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;  // parallel: any s
  t = (b * s + f) / e;
  if (t < 0.0) {
    t = 0.0;
    s = std::clamp(-c / a, 0.0, 1.0);
  } else if (t > 1.0) {
    t = 1.0;
    s = std::clamp((b - c) / a, 0.0, 1.0);
  }
}

std::optional<ContactPoint> capsule_capsule_contact(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                                                    const Eigen::Vector3d& q0, const Eigen::Vector3d& q1,
                                                    double radius) {
  double s = 0, t = 0;
  closest_segment_parameters(p0, p1, q0, q1, s, t);
  const Eigen::Vector3d on_p = p0 + s * (p1 - p0), on_q = q0 + t * (q1 - q0);
  const Eigen::Vector3d d = on_p - on_q;
  const double distance = d.norm();
  if (distance >= 2.0 * radius || distance < 1e-12) return std::nullopt;  // coincident axes: no direction
  ContactPoint c;
  c.normal = d / distance;
  c.point = on_p - radius * c.normal;
  c.depth = 2.0 * radius - distance;
  return c;
}

}  // namespace snake_dc::sim
