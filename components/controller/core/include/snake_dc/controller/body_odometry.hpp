#pragma once
/// Where the body is and where it heads, from the joint angles and the modules' IMUs alone (no
/// ground truth): nav_msgs/Odometry's pose of base_link in odom.
/// - base_link is the virtual chassis (geometry::virtual_chassis: Rollinson and Choset) of the
///   modules' positions by forward kinematics;
/// - its attitude: the head link's, as every module's IMU orientation composed with the chain's
///   forward kinematics says (the chordal mean over the modules, projected onto SO(3)), times the
///   chassis' attitude in the head's frame; heading = the chassis x axis' yaw. Roll and pitch are
///   the IMUs' (gravity); yaw drifts as theirs does;
/// - its position: the quasi-static force balance of anisotropic Coulomb friction on flat ground
///   (the model of Hu et al., "The mechanics of slithering locomotion", PNAS 2009): each sample,
///   the translation rate at which the friction forces of the modules in contact (those within
///   contact_height of the lowest) sum to zero, each module's force against its ground-plane
///   velocity with coefficient mu across / mu along = friction_ratio; solved by iteratively
///   reweighted least squares, integrated. friction_ratio -> infinity is the lateral no-slip
///   constraint. Obstacles that push the body are not in it; the drift against ground truth per
///   gait and terrain is in docs/performance.md "Odometry".
/// odom is the IMUs' gravity-aligned frame, its origin where base_link started.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <string_view>
#include <vector>

#include "snake_dc/controller/pose_filter.hpp"
#include "snake_dc/geometry/virtual_chassis.hpp"

namespace snake_dc::controller {

/// The estimate at one sample.
struct BodyPose {
  double time = 0.0;                                                ///< s
  Eigen::Vector3d position = Eigen::Vector3d::Zero();               ///< base_link in odom, m
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  ///< base_link in odom
  double heading = 0.0;                                             ///< yaw of base_link's x, rad, unwrapped
  Eigen::Vector3d linear_velocity = Eigen::Vector3d::Zero();        ///< in base_link, m/s
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();       ///< in base_link, rad/s
  double distance = 0.0;                                            ///< path length of base_link, m
};

/// How the odometry moves the chassis between samples.
enum class OdometryModel {
  /// "friction_balance": the quasi-static balance of anisotropic Coulomb friction (open ground).
  kFrictionBalance,
  /// "held_slide": the friction balance, plus: a link the joint torques say is pushed sideways
  /// (an obstacle holds it across its axis) slides along itself, not across (the no-side-slip
  /// constraint of serpentine locomotion among pegs: Transeth et al., IEEE T-RO 2008).
  kHeldSlide,
  /// "held_stance": as held_slide, but a held link does not move in the world while it pushes
  /// (the stance legs of legged odometry).
  kHeldStance,
  /// "contact_track": where the joint torques say an obstacle presses (a peak of the sideways
  /// load along the body), the obstacle stays put while the body slides past it, so the peak
  /// travels along the body as the body moves: the head moves by the pressing point's change
  /// relative to it (the peak tracked from sample to sample, a landmark along the body); the
  /// friction balance where no peak continues.
  kContactTrack,
};
/// "friction_balance", "held_slide", "held_stance" or "contact_track".
std::string_view to_string(OdometryModel model);

/// How a sliding module's friction depends on its slip direction in the friction balance.
enum class FrictionLaw {
  /// "coulomb": against the slip, mu_t along and mu_n across weighted by the slip's direction
  /// (F = -(mu_t t t^T + mu_n n n^T) u / |u|: Hu et al.'s anisotropic Coulomb friction).
  kCoulomb,
  /// "per_axis": each body axis saturates on its own (F = -mu_t sign(u_t) t - mu_n sign(u_n) n:
  /// a friction box, as the simulator's per-axis stiction anchors give it).
  kPerAxis,
};
/// "coulomb" or "per_axis".
std::string_view to_string(FrictionLaw law);

/// The ground the odometry assumes.
struct OdometryParams {
  double friction_ratio = 3.0;  ///< mu across / mu along the body (the outdoor skin: 0.3 / 0.1)
  double contact_height =
      0.005;  ///< modules within this of the lowest carry weight, m (docs/performance.md "Odometry")
  OdometryModel model = OdometryModel::kFrictionBalance;
  FrictionLaw friction_law = FrictionLaw::kPerAxis;  ///< the balance's friction law (docs/performance.md "Odometry")
  /// held_slide: a link's sideways load (N, from the joint torques' second difference along the
  /// body) at which it starts to count as held; at twice this it is fully held.
  double held_load = 2.0;
  /// held_slide: nor below this many times the body's median load (0: the absolute floor only).
  double held_contrast = 0.0;
  /// held_slide: weight of a fully held link's no-side-slip row against one sliding module's
  /// friction row (dimensionless; large = the constraint wins).
  double held_weight = 50.0;
  /// contact_track: a load peak (at least held_load) continues the last sample's peak on the same
  /// side within this arc along the body, m.
  double contact_gate = 0.05;
  PoseFilterParams filter;  ///< how sure the estimate is (pose_filter.hpp)
};

/// Each link's sideways load from the joint torques, magnitude (N, in the ground plane): the
/// bending moment's second difference along the body is the load there (beam statics: dM/ds = V,
/// dV/ds = -q). `effort` is per joint (N·m, chain order), its axis `axes_world[i]`, its station
/// `points[i]` (m). Only joints whose axis is within 60 degrees of vertical carry a ground-plane
/// moment; every link takes the load at the nearest such joint; an end joint's load is its shear.
std::vector<double> sideways_loads(const std::vector<Eigen::Vector3d>& points,
                                   const std::vector<Eigen::Vector3d>& axes_world, const std::vector<double>& effort);
/// Storage sideways_loads() reuses between calls.
struct SidewaysLoadsScratch {
  std::vector<std::size_t> joint;  // the vertical joints' indices
  std::vector<double> arc, moment;
  std::vector<double> load;  // per vertical joint, signed, N
};
/// The same into `loads`, with `scratch`: no allocation once both have held this many joints.
void sideways_loads(const std::vector<Eigen::Vector3d>& points, const std::vector<Eigen::Vector3d>& axes_world,
                    const std::vector<double>& effort, std::vector<double>& loads, SidewaysLoadsScratch& scratch);

/// A peak of the sideways load along the body: where an obstacle presses.
struct LoadPeak {
  double arc = 0.0;   ///< along the body from its first station, m
  double load = 0.0;  ///< signed, N (the sign: the side it presses from)
};
/// The stations' local maxima of |load| of at least `threshold` (N) into `out`, each placed by
/// the parabola through it and its neighbours (between stations). `arc` (m) and `load` (N, signed)
/// per station, as sideways_loads() leaves them in its scratch. No allocation once `out` held as many.
void load_peaks(const std::vector<double>& arc, const std::vector<double>& load, double threshold,
                std::vector<LoadPeak>& out);
/// The head's ground-plane velocity (m/s) that keeps each pressing point still in the world: each
/// peak of `now` that continues one of `last` (same side, within `gate` m of arc) was at the body
/// point at the last peak's arc, `dt` s ago, and is at the one at its own arc now; the points are
/// the modules' positions relative to the head (world axes) at `last_arcs` / `arcs` (m, increasing),
/// interpolated along the body. The mean over the peaks continued, and how many (0: no velocity).
int contact_velocity(const std::vector<Eigen::Vector3d>& last_points, const std::vector<double>& last_arcs,
                     const std::vector<LoadPeak>& last, const std::vector<Eigen::Vector3d>& points,
                     const std::vector<double>& arcs, const std::vector<LoadPeak>& now, double gate, double dt,
                     Eigen::Vector2d& velocity);

/// One module in the friction balance (ground plane).
struct BalanceContact {
  Eigen::Vector2d axis = Eigen::Vector2d::UnitX();     ///< the link's x axis, unit
  bool lifted = false;                                 ///< no weight on it: no friction row
  Eigen::Matrix2d held = Eigen::Matrix2d::Zero();      ///< a held link's row (held_weight * held * n n^T)
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  ///< relative to the head's origin, m/s
};
/// The head's ground-plane velocity v (m/s) at which the contacts' friction balances (sum of F_i =
/// 0, module i slipping at u_i = v + velocity_i, mu across / mu along = friction_ratio, by `law`)
/// with the held rows beside: iteratively reweighted least squares from v = 0 until a step
/// changes v by less than 1e-7 m/s, at most `max_iterations` times. per_axis's balance is the
/// least of sum |u_i . t_i| + friction_ratio |u_i . n_i| (the power its friction dissipates): for
/// links all along one axis, minus the medians of the velocities' components; it needs about 50
/// iterations where coulomb's settles in about 10.
Eigen::Vector2d balance_velocity(const std::vector<BalanceContact>& contacts, double friction_ratio, FrictionLaw law,
                                 int max_iterations = 100);

class BodyOdometry {
 public:
  explicit BodyOdometry(geometry::ChainModel chain, OdometryParams params = {});

  /// One sample at `time` (s, increasing): joint angles (rad, chain order), each module's IMU
  /// orientation (world from module, x y z w) and, for held_slide, the joint torques (N·m; empty:
  /// no link held). Returns false (nothing changes) when the sizes do not fit the chain or a value
  /// is not finite.
  bool update(double time, const std::vector<double>& q, const std::vector<std::array<double, 4>>& orientations,
              const std::vector<double>& effort = {});
  /// Per link (chain order), how held across its axis the last sample found it: 0 free, 1 held.
  const std::vector<double>& held() const { return held_; }
  const BodyPose& pose() const { return pose_; }
  bool started() const { return started_; }
  /// Starts again: the next sample is the origin.
  void reset();
  /// An external pose of base_link in odom (motion capture, a localisation): planar position (m)
  /// and heading (rad) with their covariance (x, y, yaw), an update of the filter: a sure fix
  /// moves the estimate onto it and the odometry's motion carries on from there.
  /// False (nothing changes) before the first sample or when the filter refuses it.
  bool correct(const Eigen::Vector2d& position, double heading,
               const Eigen::Matrix3d& covariance = Eigen::Matrix3d::Zero());
  /// The filter over the pose (its covariance: how sure the estimate is).
  const PoseFilter& filter() const { return filter_; }

 private:
  geometry::ChainModel chain_;
  OdometryParams params_;
  bool started_ = false;
  BodyPose internal_;  // the odometry's own estimate
  BodyPose pose_;      // internal_ with the filter's pose
  PoseFilter filter_;
  BodyPose filtered(const BodyPose& p) const;
  geometry::ChassisFrame chassis_;                           // in the head's frame, the last
  std::vector<Eigen::Vector3d> last_offsets_;                // module positions minus the head's, world axes
  Eigen::Vector3d head_position_ = Eigen::Vector3d::Zero();  // the head link's origin, odom
  Eigen::Matrix3d last_rotation_ = Eigen::Matrix3d::Identity();
  Eigen::Vector3d last_position_ = Eigen::Vector3d::Zero();
  double last_yaw_ = 0.0;
  std::vector<double> held_;
  // Storage reused by every update (no allocation in the loop once the first sample sized it).
  geometry::ChainPose shape_;
  std::vector<Eigen::Vector3d> points_, offsets_, axes_;
  std::vector<double> loads_, sorted_loads_;
  SidewaysLoadsScratch loads_scratch_;
  std::vector<double> arcs_, last_arcs_;      // the modules' arc along the body, m
  std::vector<LoadPeak> peaks_, last_peaks_;  // contact_track
  std::vector<BalanceContact> contacts_;
};

/// The rotation nearest (Frobenius) to `m`.
Eigen::Matrix3d nearest_rotation(const Eigen::Matrix3d& m);

}  // namespace snake_dc::controller
