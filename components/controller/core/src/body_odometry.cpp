#include "snake_dc/controller/body_odometry.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

namespace snake_dc::controller {

Eigen::Matrix3d nearest_rotation(const Eigen::Matrix3d& m) {
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  d(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1.0 : 1.0;
  return svd.matrixU() * d * svd.matrixV().transpose();
}

std::string_view to_string(OdometryModel model) {
  switch (model) {
    case OdometryModel::kHeldSlide:
      return "held_slide";
    case OdometryModel::kHeldStance:
      return "held_stance";
    case OdometryModel::kContactTrack:
      return "contact_track";
    default:
      return "friction_balance";
  }
}

std::string_view to_string(FrictionLaw law) { return law == FrictionLaw::kPerAxis ? "per_axis" : "coulomb"; }

std::vector<double> sideways_loads(const std::vector<Eigen::Vector3d>& points,
                                   const std::vector<Eigen::Vector3d>& axes_world, const std::vector<double>& effort) {
  std::vector<double> loads;
  SidewaysLoadsScratch scratch;
  sideways_loads(points, axes_world, effort, loads, scratch);
  return loads;
}

void sideways_loads(const std::vector<Eigen::Vector3d>& points, const std::vector<Eigen::Vector3d>& axes_world,
                    const std::vector<double>& effort, std::vector<double>& loads, SidewaysLoadsScratch& scratch) {
  const std::size_t n = points.size();
  loads.assign(n, 0.0);
  if (axes_world.size() != n || effort.size() != n || n == 0) return;
  scratch.joint.clear();
  scratch.arc.clear();
  scratch.moment.clear();
  double s = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (i > 0) s += (points[i] - points[i - 1]).norm();
    if (std::abs(axes_world[i].z()) < 0.5) continue;  // a joint bending out of the ground plane
    scratch.joint.push_back(i);
    scratch.arc.push_back(s);
    scratch.moment.push_back(effort[i] * axes_world[i].z());  // the vertical bending moment, N·m
  }
  const std::size_t m = scratch.joint.size();
  if (m < 2) return;
  auto shear = [&](std::size_t k) {  // between stations k and k + 1, N
    return (scratch.moment[k + 1] - scratch.moment[k]) / std::max(1e-6, scratch.arc[k + 1] - scratch.arc[k]);
  };
  scratch.load.resize(m);
  for (std::size_t k = 0; k < m; ++k) {
    const double before = k > 0 ? shear(k - 1) : 0.0, after = k + 1 < m ? shear(k) : 0.0;
    scratch.load[k] = after - before;
  }
  std::size_t k = 0;
  for (std::size_t i = 0; i < n; ++i) {
    while (k + 1 < m && std::abs(static_cast<double>(scratch.joint[k + 1]) - static_cast<double>(i)) <=
                            std::abs(static_cast<double>(scratch.joint[k]) - static_cast<double>(i)))
      ++k;
    loads[i] = std::abs(scratch.load[k]);
  }
}

void load_peaks(const std::vector<double>& arc, const std::vector<double>& load, double threshold,
                std::vector<LoadPeak>& out) {
  out.clear();
  const std::size_t m = std::min(arc.size(), load.size());
  for (std::size_t k = 0; k < m; ++k) {
    const double b = std::abs(load[k]);
    const double a = k > 0 ? std::abs(load[k - 1]) : 0.0, c = k + 1 < m ? std::abs(load[k + 1]) : 0.0;
    if (b < threshold || b < a || b <= c) continue;  // a plateau's last station is its peak
    double s = arc[k];
    if (k > 0 && k + 1 < m) {  // the vertex of the parabola through the three, in station steps
      const double curvature = a - 2.0 * b + c;
      const double step = std::clamp(curvature < 0.0 ? 0.5 * (a - c) / curvature : 0.0, -0.5, 0.5);
      s += step * (step < 0.0 ? arc[k] - arc[k - 1] : arc[k + 1] - arc[k]);
    }
    out.push_back({s, load[k]});
  }
}

namespace {

/// The point at arc `s` along the polyline `points` (arcs `arcs`, increasing), clamped to its ends.
Eigen::Vector3d point_at(const std::vector<Eigen::Vector3d>& points, const std::vector<double>& arcs, double s) {
  if (s <= arcs.front()) return points.front();
  for (std::size_t i = 1; i < arcs.size(); ++i)
    if (s <= arcs[i]) {
      const double f = (s - arcs[i - 1]) / std::max(1e-9, arcs[i] - arcs[i - 1]);
      return points[i - 1] + f * (points[i] - points[i - 1]);
    }
  return points.back();
}

}  // namespace

int contact_velocity(const std::vector<Eigen::Vector3d>& last_points, const std::vector<double>& last_arcs,
                     const std::vector<LoadPeak>& last, const std::vector<Eigen::Vector3d>& points,
                     const std::vector<double>& arcs, const std::vector<LoadPeak>& now, double gate, double dt,
                     Eigen::Vector2d& velocity) {
  velocity.setZero();
  if (!(dt > 0.0) || points.empty() || last_points.empty() || arcs.size() != points.size() ||
      last_arcs.size() != last_points.size())
    return 0;
  int continued = 0;
  for (const LoadPeak& p : now) {
    const LoadPeak* before = nullptr;
    double nearest = gate;
    for (const LoadPeak& q : last)
      if ((q.load > 0.0) == (p.load > 0.0) && std::abs(q.arc - p.arc) <= nearest) {
        nearest = std::abs(q.arc - p.arc);
        before = &q;
      }
    if (!before) continue;
    // The obstacle stays put: head + point(before) then = head + point(p) now.
    velocity += (point_at(last_points, last_arcs, before->arc) - point_at(points, arcs, p.arc)).head<2>() / dt;
    ++continued;
  }
  if (continued > 0) velocity /= continued;
  return continued;
}

Eigen::Vector2d balance_velocity(const std::vector<BalanceContact>& contacts, double friction_ratio, FrictionLaw law,
                                 int max_iterations) {
  Eigen::Vector2d v = Eigen::Vector2d::Zero();
  constexpr double kSpeedFloor = 1e-4;  // m/s: below it a module counts as sticking
  // A held row's weight is against a friction row at the typical sliding speed: friction rows
  // are divided by the module's speed, so held rows are divided by the mean one.
  for (int iteration = 0; iteration < max_iterations && !contacts.empty(); ++iteration) {
    Eigen::Matrix2d a = 1e-9 * Eigen::Matrix2d::Identity();
    Eigen::Vector2d b = Eigen::Vector2d::Zero();
    double mean_speed = 0.0;
    for (const auto& c : contacts) mean_speed += (v + c.velocity).norm() / static_cast<double>(contacts.size());
    for (const auto& c : contacts) {
      // A friction row divided by the slip it resists: the reweighting that makes least squares
      // solve the balance (coulomb: by the slip's speed; per_axis: each axis by its own slip).
      const Eigen::Vector2d u = v + c.velocity, side(-c.axis.y(), c.axis.x());
      Eigen::Matrix2d weighted = c.held / std::max(kSpeedFloor, mean_speed);
      if (!c.lifted) {
        const Eigen::Matrix2d along = c.axis * c.axis.transpose(), across = side * side.transpose();
        if (law == FrictionLaw::kPerAxis)
          weighted += along / std::max(kSpeedFloor, std::abs(u.dot(c.axis))) +
                      friction_ratio * across / std::max(kSpeedFloor, std::abs(u.dot(side)));
        else
          weighted += (along + friction_ratio * across) / std::max(kSpeedFloor, u.norm());
      }
      a += weighted;
      b -= weighted * c.velocity;
    }
    const Eigen::Vector2d next = a.ldlt().solve(b);
    const bool settled = (next - v).norm() < 1e-7;  // m/s
    v = next;
    if (settled) break;
  }
  return v;
}

BodyOdometry::BodyOdometry(geometry::ChainModel chain, OdometryParams params)
    : chain_(std::move(chain)), params_(params), filter_(params.filter) {
  contacts_.reserve(chain_.size());
  peaks_.reserve(chain_.size());  // at most one per station: no allocation in the loop
  last_peaks_.reserve(chain_.size());
}

void BodyOdometry::reset() {
  started_ = false;
  pose_ = internal_ = BodyPose{};
  last_offsets_.clear();
  last_arcs_.clear();
  last_peaks_.clear();
  held_.clear();
  head_position_.setZero();
  filter_.reset(0.0);
}

bool BodyOdometry::update(double time, const std::vector<double>& q,
                          const std::vector<std::array<double, 4>>& orientations, const std::vector<double>& effort) {
  const std::size_t n = chain_.size();
  if (q.size() != n || orientations.size() != n || n < 2 || (!effort.empty() && effort.size() != n)) return false;
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(q[i]) || (!effort.empty() && !std::isfinite(effort[i]))) return false;
    for (double v : orientations[i])
      if (!std::isfinite(v)) return false;
  }
  if (started_ && !(time > pose_.time)) return false;
  geometry::chain_pose(chain_, q, shape_);
  const geometry::ChainPose& shape = shape_;

  // The head's attitude, as each module's IMU and the chain say.
  Eigen::Matrix3d sum = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    const auto& o = orientations[i];
    const Eigen::Quaterniond module(o[3], o[0], o[1], o[2]);
    sum += module.normalized().toRotationMatrix() * shape.link_rotations[i].transpose();
  }
  const Eigen::Matrix3d head = nearest_rotation(sum);

  points_.resize(n + 1);
  points_[0].setZero();  // the head link itself
  for (std::size_t i = 0; i < n; ++i) points_[i + 1] = shape.module_positions[i];
  chassis_ = geometry::virtual_chassis(points_, started_ ? &chassis_ : nullptr);

  offsets_.resize(n);
  for (std::size_t i = 0; i < n; ++i) offsets_[i] = head * shape.module_positions[i];
  const std::vector<Eigen::Vector3d>& offsets = offsets_;
  held_.assign(n, 0.0);
  const bool tracking = params_.model == OdometryModel::kContactTrack;
  peaks_.clear();
  if (tracking) {
    arcs_.resize(n);
    for (std::size_t i = 0; i < n; ++i) arcs_[i] = i == 0 ? 0.0 : arcs_[i - 1] + (offsets[i] - offsets[i - 1]).norm();
  }
  if (params_.model != OdometryModel::kFrictionBalance && !effort.empty()) {
    axes_.resize(n);
    for (std::size_t i = 0; i < n; ++i)
      axes_[i] = head * (i == 0 ? Eigen::Matrix3d::Identity() : shape.link_rotations[i - 1]) * chain_.axes[i];
    sideways_loads(offsets, axes_, effort, loads_, loads_scratch_);
    if (tracking) load_peaks(loads_scratch_.arc, loads_scratch_.load, params_.held_load, peaks_);
  }
  if (params_.model != OdometryModel::kFrictionBalance && !tracking && !effort.empty()) {
    // Against the body's median load too: friction loads every link alike, an obstacle a few.
    sorted_loads_ = loads_;
    std::nth_element(sorted_loads_.begin(), sorted_loads_.begin() + static_cast<std::ptrdiff_t>(n / 2),
                     sorted_loads_.end());
    const double floor = std::max(params_.held_load, params_.held_contrast * sorted_loads_[n / 2]);
    for (std::size_t i = 0; i < n; ++i) held_[i] = std::clamp(loads_[i] / floor - 1.0, 0.0, 1.0);
  }
  const double dt = started_ ? time - pose_.time : 0.0;
  if (started_) {
    // The head's ground-plane velocity v at which the friction forces of the modules in contact
    // balance (balance_velocity), each module's velocity relative to the head's origin from the
    // shape's change.
    double lowest = offsets[0].z();
    for (const auto& o : offsets) lowest = std::min(lowest, o.z());
    std::vector<BalanceContact>& contacts = contacts_;
    contacts.clear();
    for (std::size_t i = 0; i < n; ++i) {
      const bool lifted = offsets[i].z() > lowest + params_.contact_height;  // no weight on it
      if (lifted && held_[i] == 0.0) continue;  // a held link is held by the obstacle, not the ground
      const Eigen::Vector3d along = head * shape.link_rotations[i].col(0);
      Eigen::Vector2d t(along.x(), along.y());
      if (t.norm() < 1e-6) continue;  // a link standing upright
      t.normalize();
      const Eigen::Vector2d nrm(-t.y(), t.x());
      const Eigen::Matrix2d across = nrm * nrm.transpose();
      contacts.push_back({t, lifted,
                          params_.held_weight * held_[i] *
                              (params_.model == OdometryModel::kHeldStance ? Eigen::Matrix2d::Identity() : across),
                          ((offsets[i] - last_offsets_[i]) / dt).head<2>()});
    }
    Eigen::Vector2d v = balance_velocity(contacts, params_.friction_ratio, params_.friction_law);
    Eigen::Vector2d tracked;
    if (tracking && contact_velocity(last_offsets_, last_arcs_, last_peaks_, offsets, arcs_, peaks_,
                                     params_.contact_gate, dt, tracked) > 0)
      v = tracked;
    head_position_.head<2>() += v * dt;
  }
  last_offsets_ = offsets;
  if (tracking) {
    last_arcs_.assign(arcs_.begin(), arcs_.end());
    last_peaks_.assign(peaks_.begin(), peaks_.end());
  }

  const Eigen::Matrix3d rotation = head * chassis_.rotation;
  Eigen::Vector3d position = head_position_ + head * chassis_.origin;
  if (!started_) {
    // odom's origin: where base_link starts (ground-plane), the IMUs' gravity-aligned axes.
    head_position_.head<2>() -= position.head<2>();
    position.head<2>().setZero();
    internal_ = BodyPose{};
    last_yaw_ = std::atan2(rotation(1, 0), rotation(0, 0));
    internal_.heading = last_yaw_;
    filter_.reset(internal_.heading);
  } else {
    const double yaw = std::atan2(rotation(1, 0), rotation(0, 0));
    const double dyaw = std::remainder(yaw - last_yaw_, 2.0 * M_PI);
    // The step in base_link's ground-plane axes at its start, to the filter.
    const Eigen::Vector2d step = Eigen::Rotation2Dd(-internal_.heading) * (position - last_position_).head<2>();
    filter_.predict(step.x(), step.y(), dyaw, dt);
    internal_.heading += dyaw;
    last_yaw_ = yaw;
    internal_.linear_velocity = rotation.transpose() * (position - last_position_) / dt;
    const Eigen::AngleAxisd turn(last_rotation_.transpose() * rotation);
    internal_.angular_velocity = turn.axis() * turn.angle() / dt;
    internal_.distance += (position - last_position_).head<2>().norm();
  }
  internal_.time = time;
  internal_.position = position;
  internal_.orientation = Eigen::Quaterniond(rotation);
  last_rotation_ = rotation;
  last_position_ = position;
  started_ = true;
  pose_ = filtered(internal_);
  return true;
}

bool BodyOdometry::correct(const Eigen::Vector2d& position, double heading, const Eigen::Matrix3d& covariance) {
  if (!started_) return false;
  // The filter's yaw is unwrapped: the fix's heading is taken nearest to it.
  const double yaw = filter_.state()[PoseFilter::kYaw];
  if (!filter_.update_pose({position.x(), position.y(), yaw + std::remainder(heading - yaw, 2.0 * M_PI)}, covariance))
    return false;
  pose_ = filtered(internal_);
  return true;
}

BodyPose BodyOdometry::filtered(const BodyPose& p) const {
  BodyPose out = p;
  const PoseFilter::State& x = filter_.state();
  const double turn = x[PoseFilter::kYaw] - p.heading;
  out.position.head<2>() = x.head<2>();
  out.orientation = Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitZ()) * p.orientation;
  out.heading = x[PoseFilter::kYaw];
  return out;  // velocities are in base_link and the path length is the body's own: unchanged
}

}  // namespace snake_dc::controller
