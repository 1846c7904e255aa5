#include "compliant_contact.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "robot_assembly.hpp"

namespace snake_dc::sim::detail {

namespace {

namespace dd = dart::dynamics;

/// The body's velocity at a world point, m/s.
Eigen::Vector3d point_velocity(const dd::BodyNode* body, const Eigen::Vector3d& world_point) {
  return body->getLinearVelocity(body->getWorldTransform().inverse() * world_point);
}

void push(dd::BodyNode* body, const Eigen::Vector3d& force, const Eigen::Vector3d& world_point) {
  body->addExtForce(force, body->getWorldTransform().inverse() * world_point, false, true);
}

}  // namespace

CompliantContacts::CompliantContacts(std::vector<dd::BodyNode*> bodies, std::vector<double> lengths,
                                     const std::vector<Obstacle>& obstacles, const CompliantContactParams& params)
    : bodies_(std::move(bodies)), lengths_(std::move(lengths)), params_(params) {
  Eigen::Vector2d lo(0, 0), hi(0, 0);
  for (const auto& o : obstacles) {
    StaticObstacle s;
    s.centre = Eigen::Vector3d(o.x, o.y, o.z);
    if (o.radius > 0) {  // a peg standing on the ground, 2 z tall
      s.peg = true;
      s.cylinder.axis = Eigen::Vector2d(o.x, o.y);
      s.cylinder.radius = o.radius;
      s.cylinder.bottom = 0.0;
      s.cylinder.top = 2.0 * o.z;
      s.reach = std::hypot(o.radius, o.z);
    } else {
      s.box.centre = s.centre;
      s.box.rotation =
          (Eigen::AngleAxisd(o.yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(o.pitch, Eigen::Vector3d::UnitY()) *
           Eigen::AngleAxisd(o.roll, Eigen::Vector3d::UnitX()))
              .toRotationMatrix();
      s.box.half = 0.5 * Eigen::Vector3d(o.sx, o.sy, o.sz);
      s.reach = s.box.half.norm();
    }
    if (obstacles_.empty()) lo = hi = s.centre.head<2>();
    lo = lo.cwiseMin(s.centre.head<2>() - Eigen::Vector2d::Constant(s.reach));
    hi = hi.cwiseMax(s.centre.head<2>() + Eigen::Vector2d::Constant(s.reach));
    obstacles_.push_back(s);
  }
  origin_ = lo;
  columns_ = std::max(1, static_cast<int>(std::ceil((hi.x() - lo.x()) / cell_)));
  rows_ = std::max(1, static_cast<int>(std::ceil((hi.y() - lo.y()) / cell_)));
  grid_.resize(static_cast<std::size_t>(columns_ * rows_));
  for (std::size_t i = 0; i < obstacles_.size(); ++i) {
    const Eigen::Vector2d c = obstacles_[i].centre.head<2>();
    const double reach = obstacles_[i].reach;
    const int x0 = std::clamp(static_cast<int>((c.x() - reach - origin_.x()) / cell_), 0, columns_ - 1);
    const int x1 = std::clamp(static_cast<int>((c.x() + reach - origin_.x()) / cell_), 0, columns_ - 1);
    const int y0 = std::clamp(static_cast<int>((c.y() - reach - origin_.y()) / cell_), 0, rows_ - 1);
    const int y1 = std::clamp(static_cast<int>((c.y() + reach - origin_.y()) / cell_), 0, rows_ - 1);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) grid_[static_cast<std::size_t>(y * columns_ + x)].push_back(static_cast<int>(i));
  }
  seen_.assign(obstacles_.size(), 0);
}

int CompliantContacts::touch_obstacle(int i, const Eigen::Vector3d& a, const Eigen::Vector3d& b, ContactPoint out[2],
                                      int feature[2]) const {
  const StaticObstacle& o = obstacles_[static_cast<std::size_t>(i)];
  return o.peg ? capsule_cylinder_contacts(a, b, kBodyRadius, o.cylinder, out, feature)
               : capsule_box_contacts(a, b, kBodyRadius, o.box, out, feature);
}

void CompliantContacts::segment(int body, Eigen::Vector3d& a, Eigen::Vector3d& b) const {
  const auto& tf = bodies_[static_cast<std::size_t>(body)]->getWorldTransform();
  const double length = lengths_[static_cast<std::size_t>(body)];
  const double from = length > 2 * kBodyRadius ? kBodyRadius : 0.5 * length;  // a sphere when short
  a = tf * Eigen::Vector3d(from, 0, 0);
  b = tf * Eigen::Vector3d(length - from, 0, 0);
}

void CompliantContacts::obstacles_near(const Eigen::Vector3d& a, const Eigen::Vector3d& b, std::vector<int>& out) {
  out.clear();
  if (obstacles_.empty()) return;
  ++query_;
  const Eigen::Vector2d lo = a.head<2>().cwiseMin(b.head<2>()) - Eigen::Vector2d::Constant(kBodyRadius);
  const Eigen::Vector2d hi = a.head<2>().cwiseMax(b.head<2>()) + Eigen::Vector2d::Constant(kBodyRadius);
  const int x0 = std::clamp(static_cast<int>(std::floor((lo.x() - origin_.x()) / cell_)), 0, columns_ - 1);
  const int x1 = std::clamp(static_cast<int>(std::floor((hi.x() - origin_.x()) / cell_)), 0, columns_ - 1);
  const int y0 = std::clamp(static_cast<int>(std::floor((lo.y() - origin_.y()) / cell_)), 0, rows_ - 1);
  const int y1 = std::clamp(static_cast<int>(std::floor((hi.y() - origin_.y()) / cell_)), 0, rows_ - 1);
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x)
      for (int i : grid_[static_cast<std::size_t>(y * columns_ + x)]) {
        if (seen_[static_cast<std::size_t>(i)] == query_) continue;
        seen_[static_cast<std::size_t>(i)] = query_;
        out.push_back(i);
      }
  std::sort(out.begin(), out.end());  // the same order whatever the cells: deterministic forces
}

void CompliantContacts::add_static_contact(int body, Feature other, const ContactPoint& c, double mu_axial,
                                           double mu_lateral, double dt, std::vector<Contact>& next) {
  dd::BodyNode* bn = bodies_[static_cast<std::size_t>(body)];
  const Eigen::Vector3d v = point_velocity(bn, c.point);
  const double vn = v.dot(c.normal);
  const double normal_force = std::max(0.0, params_.stiffness * c.depth - params_.damping * vn);
  // The stretch carried over from the last step, in today's tangent plane, plus this step's slip.
  Eigen::Vector3d stretch = Eigen::Vector3d::Zero();
  for (const auto& old : contacts_)
    if (old.body == body && old.other == other) stretch = old.stretch;
  const Eigen::Vector3d vt = v - vn * c.normal;
  stretch -= stretch.dot(c.normal) * c.normal;
  stretch += vt * dt;
  Eigen::Vector3d axial = bn->getWorldTransform().linear().col(0);
  axial -= axial.dot(c.normal) * c.normal;
  if (axial.norm() < 1e-9) axial = c.normal.unitOrthogonal();  // standing on end: any tangent
  axial.normalize();
  const Eigen::Vector3d across = c.normal.cross(axial);
  const Eigen::Vector3d axes[2] = {axial, across};
  const double limits[2] = {mu_axial * normal_force, mu_lateral * normal_force};
  Eigen::Vector3d friction = Eigen::Vector3d::Zero();
  Eigen::Vector3d kept = Eigen::Vector3d::Zero();
  for (int k = 0; k < 2; ++k) {
    const double d = stretch.dot(axes[k]);
    double f = -params_.anchor_stiffness * d - params_.anchor_damping * vt.dot(axes[k]);
    double held = d;
    if (std::abs(f) > limits[k]) {
      f = std::copysign(limits[k], f);
      held = -f / params_.anchor_stiffness;  // the anchor slides: the spring alone carries the limit
    }
    friction += f * axes[k];
    kept += held * axes[k];
  }
  push(bn, normal_force * c.normal + friction, c.point);
  next.push_back({body, other, kept});
}

void CompliantContacts::add_self_contact(int body, int other, const ContactPoint& c, std::vector<Contact>& next) {
  dd::BodyNode* a = bodies_[static_cast<std::size_t>(body)];
  dd::BodyNode* b = bodies_[static_cast<std::size_t>(other)];
  const Eigen::Vector3d on_b = c.point - c.depth * c.normal;  // b's surface point
  const Eigen::Vector3d v = point_velocity(a, c.point) - point_velocity(b, on_b);
  const double vn = v.dot(c.normal);
  const double normal_force = std::max(0.0, params_.stiffness * c.depth - params_.damping * vn);
  // Skin on skin: Coulomb friction regularised by the normal damper's rate (no anchor: both move).
  const Eigen::Vector3d vt = v - vn * c.normal;
  const double speed = vt.norm();
  const double mu = std::min(params_.mu_axial, params_.mu_lateral);
  const Eigen::Vector3d friction = speed > 1e-12
                                       ? Eigen::Vector3d(-vt * std::min(params_.damping, mu * normal_force / speed))
                                       : Eigen::Vector3d::Zero();
  const Eigen::Vector3d force = normal_force * c.normal + friction;
  push(a, force, c.point);
  push(b, -force, on_b);
  next.push_back({body, {Feature::kBody, other}, Eigen::Vector3d::Zero()});
}

void CompliantContacts::apply(double dt) {
  std::vector<Contact> next;
  next.reserve(contacts_.size() + 8);
  const int n = static_cast<int>(bodies_.size());
  std::vector<Eigen::Vector3d> from(static_cast<std::size_t>(n)), to(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) segment(i, from[static_cast<std::size_t>(i)], to[static_cast<std::size_t>(i)]);
  std::vector<int> near;
  const double mu_obstacle_axial = std::min(params_.mu_axial, params_.mu_obstacle);
  const double mu_obstacle_lateral = std::min(params_.mu_lateral, params_.mu_obstacle);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d& a = from[static_cast<std::size_t>(i)];
    const Eigen::Vector3d& b = to[static_cast<std::size_t>(i)];
    const Eigen::Vector3d ends[2] = {a, b};
    const int end_count = (a - b).squaredNorm() > 0 ? 2 : 1;
    for (int e = 0; e < end_count; ++e)
      if (auto c = sphere_ground_contact(ends[e], kBodyRadius))
        add_static_contact(i, {Feature::kGround, e}, *c, params_.mu_axial, params_.mu_lateral, dt, next);
    obstacles_near(a, b, near);
    const Eigen::Vector3d mid = 0.5 * (a + b);
    const double half = 0.5 * (b - a).norm();
    for (int r : near) {
      const StaticObstacle& o = obstacles_[static_cast<std::size_t>(r)];
      if ((o.centre - mid).norm() > o.reach + half + kBodyRadius) continue;
      ContactPoint touching[2];
      int which[2];
      const int count = touch_obstacle(r, a, b, touching, which);
      for (int k = 0; k < count; ++k)
        add_static_contact(i, {Feature::kObstacle, 3 * r + which[k]}, touching[k], mu_obstacle_axial,
                           mu_obstacle_lateral, dt, next);
    }
    for (int j = i + 2; j < n; ++j) {  // adjacent bodies share a joint and never collide
      const Eigen::Vector3d& p = from[static_cast<std::size_t>(j)];
      const Eigen::Vector3d& q = to[static_cast<std::size_t>(j)];
      if ((0.5 * (p + q) - mid).norm() > half + 0.5 * (q - p).norm() + 2 * kBodyRadius) continue;
      if (auto c = capsule_capsule_contact(a, b, p, q, kBodyRadius)) add_self_contact(i, j, *c, next);
    }
  }
  contacts_ = std::move(next);
}

std::size_t CompliantContacts::self_count() const {
  return static_cast<std::size_t>(std::count_if(contacts_.begin(), contacts_.end(),
                                                [](const Contact& c) { return c.other.kind == Feature::kBody; }));
}

std::vector<std::string> CompliantContacts::pairs() const {
  std::vector<std::string> out;
  for (const auto& c : contacts_) {
    std::string other;
    if (c.other.kind == Feature::kGround)
      other = "ground";
    else if (c.other.kind == Feature::kBody)
      other = bodies_[static_cast<std::size_t>(c.other.index)]->getName();
    else
      other = (obstacles_[static_cast<std::size_t>(c.other.index / 3)].peg ? "peg_" : "rock_") +
              std::to_string(c.other.index / 3);
    out.push_back(bodies_[static_cast<std::size_t>(c.body)]->getName() + " <-> " + other);
  }
  return out;
}

}  // namespace snake_dc::sim::detail
