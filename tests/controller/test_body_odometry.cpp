// The odometry against closed forms: a body standing still stays at the origin with the IMUs'
// heading; a body that follows its own path (each link along the curve, as the lateral no-slip
// model assumes) is tracked to a small part of the distance; a body sliding sideways or along
// itself (what the model cannot see) is not; bad samples change nothing. The balance's closed
// forms per law and with the held-link models' rows (held_slide's channel, held_stance's link).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "../helpers/test_support.hpp"
#include "snake_dc/controller/body_odometry.hpp"
#include "snake_dc/robot_model/urdf_chain.hpp"

using namespace snake_dc;
using namespace snake_dc::controller;
using namespace snake_dc::test;

namespace {

/// The lateral no-slip limit of the friction balance (friction ratio 1e4), contacts within 1 cm.
OdometryParams no_slip() {
  OdometryParams p;
  p.friction_ratio = 1e4;
  p.contact_height = 0.01;
  return p;
}

geometry::ChainModel sea_snake() {
  return robot_model::read_urdf_chain(read_text(source("config/robots/sea_snake.urdf")), "sea_snake.urdf");
}

/// What the modules report for a body whose head link is at `head` with yaw `yaw` and joint
/// angles `q`: each IMU's world orientation; and where the true virtual chassis is.
struct Sample {
  std::vector<std::array<double, 4>> orientations;
  Eigen::Vector3d chassis = Eigen::Vector3d::Zero();
  double chassis_yaw = 0.0;
};

Sample sample(const geometry::ChainModel& chain, const Eigen::Vector3d& head, double yaw,
              const std::vector<double>& q) {
  const auto pose = geometry::chain_pose(chain, q);
  const Eigen::Matrix3d r = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  Sample s;
  std::vector<Eigen::Vector3d> points = {head};
  for (std::size_t i = 0; i < q.size(); ++i) {
    const Eigen::Quaterniond o(r * pose.link_rotations[i]);
    s.orientations.push_back({o.x(), o.y(), o.z(), o.w()});
    points.push_back(head + r * pose.module_positions[i]);
  }
  const auto vc = geometry::virtual_chassis(points);
  s.chassis = vc.origin;
  s.chassis_yaw = std::atan2(vc.rotation(1, 0), vc.rotation(0, 0));
  return s;
}

/// A body following the path y = a sin(2 pi x / wavelength) head first toward -x (its links'
/// x axes point tailward): the head link's origin at path parameter x0, each lateral joint on the
/// path a chord of its link pair behind the one before. Returns the head, its yaw and q.
struct OnPath {
  Eigen::Vector3d head;
  double yaw;
  std::vector<double> q;
};

OnPath on_path(double x0, double a, double wavelength) {
  auto point = [&](double x) { return Eigen::Vector3d(x, a * std::sin(2 * M_PI * x / wavelength), 0.0); };
  // The point on the path behind (x larger) `from` at distance `d`: bisection on x.
  auto behind = [&](double x_from, double d) {
    double lo = x_from, hi = x_from + d;
    for (int k = 0; k < 60; ++k) {
      const double mid = 0.5 * (lo + hi);
      ((point(mid) - point(x_from)).norm() < d ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  };
  OnPath p;
  p.head = point(x0);
  std::vector<double> xs = {x0, behind(x0, 0.032)};  // the head link, then 7 lateral pairs
  for (int j = 0; j < 7; ++j) xs.push_back(behind(xs.back(), 0.128));
  std::vector<double> yaws;
  for (std::size_t k = 0; k + 1 < xs.size(); ++k) {
    const Eigen::Vector3d d = point(xs[k + 1]) - point(xs[k]);
    yaws.push_back(std::atan2(d.y(), d.x()));
  }
  p.yaw = yaws[0];
  p.q.assign(16, 0.0);
  for (std::size_t j = 0; j < 8; ++j) p.q[2 * j] = (j + 1 < yaws.size() ? yaws[j + 1] : yaws[j]) - yaws[j];
  return p;
}

/// Five modules of a straight body along x on the ground, each moving relative to the head's
/// origin at its own velocity (m/s); medians of the components: x 0.03, y 0.02.
std::vector<BalanceContact> straight_body() {
  std::vector<BalanceContact> straight;
  for (const Eigen::Vector2d& w :
       {Eigen::Vector2d(0.10, 0.00), Eigen::Vector2d(0.00, 0.10), Eigen::Vector2d(0.20, 0.30),
        Eigen::Vector2d(-0.05, 0.02), Eigen::Vector2d(0.03, -0.04)})
    straight.push_back({Eigen::Vector2d::UnitX(), false, Eigen::Matrix2d::Zero(), w});
  return straight;
}

}  // namespace

TEST(BodyOdometry, ABodyStandingStillStaysAtTheOriginWithTheImusHeading) {
  const auto chain = sea_snake();
  BodyOdometry odometry(chain);
  std::vector<double> q(16, 0.0);
  q[4] = 0.3;
  q[8] = -0.2;
  const Sample s = sample(chain, Eigen::Vector3d(2.0, -1.0, 0.0), 0.7, q);
  for (int k = 0; k < 50; ++k) ASSERT_TRUE(odometry.update(0.005 * k, q, s.orientations));
  EXPECT_LT(odometry.pose().position.norm(), 1e-12);
  EXPECT_NEAR(odometry.pose().heading, s.chassis_yaw, 1e-9);
  EXPECT_LT(odometry.pose().linear_velocity.norm(), 1e-9);
  EXPECT_EQ(odometry.pose().distance, 0.0);
}

TEST(BodyOdometry, ABodyFollowingItsOwnPathIsTrackedToAFewPercentOfTheDistance) {
  // Far more friction across the body than along it: the no-slip limit this motion obeys.
  const auto chain = sea_snake();
  BodyOdometry odometry(chain, no_slip());
  const double a = 0.12, wavelength = 0.9, speed = 0.05;  // m, m, m/s along x (head first: -x)
  const double dt = 0.005;
  Sample first, last;
  for (int k = 0; k <= 2000; ++k) {  // 10 s, 0.5 m
    const OnPath p = on_path(-speed * dt * k, a, wavelength);
    const Sample s = sample(chain, p.head, p.yaw, p.q);
    if (k == 0) first = s;
    last = s;
    ASSERT_TRUE(odometry.update(dt * k, p.q, s.orientations));
  }
  const Eigen::Vector2d truth = (last.chassis - first.chassis).head<2>();
  const Eigen::Vector2d estimate = odometry.pose().position.head<2>();
  ASSERT_GT(truth.norm(), 0.4);
  // 4.3 % measured: a chain of chords on a curve is not exactly free of sideways slip (its
  // module points cut the corners).
  EXPECT_LT((estimate - truth).norm(), 0.05 * truth.norm())
      << "estimate " << estimate.transpose() << ", truth " << truth.transpose();
  // The IMUs' heading, exactly (unwrapped from the start).
  EXPECT_NEAR(std::remainder(odometry.pose().heading - last.chassis_yaw, 2 * M_PI), 0.0, 1e-9);
}

// An external pose (motion capture): the estimate jumps onto it and carries the odometry's own
// motion from there, turned by the heading correction.
TEST(BodyOdometry, AnExternalPoseCorrectsTheEstimateAndTheMotionContinuesFromIt) {
  const auto chain = sea_snake();
  BodyOdometry odometry(chain, no_slip());
  BodyOdometry reference(chain, no_slip());  // the same samples, never corrected
  const double dt = 0.005, speed = 0.05;
  double heading_at_fix = 0;
  Eigen::Vector2d at_fix;
  for (int k = 0; k <= 800; ++k) {
    const OnPath p = on_path(-speed * dt * k, 0.12, 0.9);
    const Sample s = sample(chain, p.head, p.yaw, p.q);
    ASSERT_TRUE(odometry.update(dt * k, p.q, s.orientations));
    ASSERT_TRUE(reference.update(dt * k, p.q, s.orientations));
    if (k == 400) {
      odometry.correct({1.0, 2.0}, M_PI / 2);
      EXPECT_NEAR(odometry.pose().position.x(), 1.0, 1e-12);
      EXPECT_NEAR(odometry.pose().position.y(), 2.0, 1e-12);
      EXPECT_NEAR(odometry.pose().heading, M_PI / 2, 1e-12);
      const Eigen::Vector3d x_axis = odometry.pose().orientation * Eigen::Vector3d::UnitX();
      EXPECT_NEAR(std::atan2(x_axis.y(), x_axis.x()), M_PI / 2, 1e-9) << "the orientation turns with the heading";
      heading_at_fix = reference.pose().heading;
      at_fix = reference.pose().position.head<2>();
    }
  }
  // What the uncorrected odometry did after the fix, turned by (pi/2 - its heading then).
  const Eigen::Rotation2Dd turn(M_PI / 2 - heading_at_fix);
  const Eigen::Vector2d expected = Eigen::Vector2d(1.0, 2.0) + turn * (reference.pose().position.head<2>() - at_fix);
  EXPECT_LT((odometry.pose().position.head<2>() - expected).norm(), 1e-9);
  EXPECT_NEAR(odometry.pose().heading - reference.pose().heading, M_PI / 2 - heading_at_fix, 1e-9);
  EXPECT_EQ(odometry.pose().distance, reference.pose().distance) << "the body's own path length";
  EXPECT_LT((odometry.pose().linear_velocity - reference.pose().linear_velocity).norm(), 1e-12);
}

TEST(BodyOdometry, SlidingSidewaysOrAlongAStraightBodyIsWhatItCannotSee) {
  const auto chain = sea_snake();
  const std::vector<double> q(16, 0.0);
  for (const Eigen::Vector3d& direction : {Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(1, 0, 0)}) {
    BodyOdometry odometry(chain);
    for (int k = 0; k <= 200; ++k) {
      const Sample s = sample(chain, direction * 0.001 * k, 0.0, q);  // 0.2 m, rigid
      ASSERT_TRUE(odometry.update(0.005 * k, q, s.orientations));
    }
    EXPECT_LT(odometry.pose().position.norm(), 1e-9) << direction.transpose();
  }
}

TEST(BodyOdometry, SamplesThatDoNotFitOrGoBackInTimeChangeNothing) {
  const auto chain = sea_snake();
  BodyOdometry odometry(chain);
  std::vector<double> q(16, 0.0);
  const Sample s = sample(chain, Eigen::Vector3d::Zero(), 0.0, q);
  ASSERT_TRUE(odometry.update(1.0, q, s.orientations));
  EXPECT_FALSE(odometry.update(1.0, q, s.orientations));  // not later
  EXPECT_FALSE(odometry.update(2.0, std::vector<double>(15, 0.0), s.orientations));
  auto bad = q;
  bad[3] = std::nan("");
  EXPECT_FALSE(odometry.update(2.0, bad, s.orientations));
  EXPECT_EQ(odometry.pose().time, 1.0);
  odometry.reset();
  EXPECT_FALSE(odometry.started());
}

// The friction balance per law. per_axis's balance is the least of the power its friction
// dissipates, sum |u . t| + ratio |u . n|: for links all along x that decouples into minus the
// medians of the module velocities' components; for a bent body it is checked against a search
// of that power over a grid. coulomb's, for the same straight body, couples the two.
TEST(BalanceVelocity, PerAxisIsTheLeastDissipationAndForAStraightBodyTheMedians) {
  const std::vector<BalanceContact> straight = straight_body();
  // medians: x of {0.10, 0, 0.20, -0.05, 0.03} = 0.03, y of {0, 0.10, 0.30, 0.02, -0.04} = 0.02
  const Eigen::Vector2d v = balance_velocity(straight, 3.0, FrictionLaw::kPerAxis);
  EXPECT_NEAR(v.x(), -0.03, 1e-3);
  EXPECT_NEAR(v.y(), -0.02, 1e-3);
  const Eigen::Vector2d coulomb = balance_velocity(straight, 3.0, FrictionLaw::kCoulomb);
  EXPECT_GT((coulomb - v).norm(), 5e-3) << "the direction law couples the axes: " << coulomb.transpose();

  auto power = [](const std::vector<BalanceContact>& cs, const Eigen::Vector2d& head, double ratio) {
    double p = 0.0;
    for (const auto& c : cs) {
      const Eigen::Vector2d u = head + c.velocity, n(-c.axis.y(), c.axis.x());
      p += std::abs(u.dot(c.axis)) + ratio * std::abs(u.dot(n));
    }
    return p;
  };
  // A bent body: 8 links on an arc of the serpenoid, velocities of a lateral wave.
  std::vector<BalanceContact> bent;
  for (int i = 0; i < 8; ++i) {
    const double a = 0.6 * std::sin(0.8 * i);
    bent.push_back({Eigen::Vector2d(std::cos(a), std::sin(a)), false, Eigen::Matrix2d::Zero(),
                    Eigen::Vector2d(0.02 * std::cos(0.8 * i + 1.0), 0.05 * std::sin(0.8 * i + 0.3))});
  }
  const Eigen::Vector2d found = balance_velocity(bent, 3.0, FrictionLaw::kPerAxis);
  double best = 1e9;
  for (int i = -300; i <= 300; ++i)
    for (int j = -300; j <= 300; ++j) best = std::min(best, power(bent, Eigen::Vector2d(0.0005 * i, 0.0005 * j), 3.0));
  EXPECT_LE(power(bent, found, 3.0), best + 1e-4) << found.transpose();
  // 12 iterations (the odometry's count before the law could be chosen) stop short of it.
  EXPECT_GT(power(bent, balance_velocity(bent, 3.0, FrictionLaw::kPerAxis, 12), 3.0), best + 0.01);
}

TEST(LoadPeaks, AreTheLocalMaximaAboveTheThresholdPlacedByTheirParabola) {
  const std::vector<double> arc = {0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6};
  std::vector<LoadPeak> peaks;
  // A symmetric peak at 0.2 m; an asymmetric one at 0.5 m, leaning toward its larger neighbour:
  // the vertex of the parabola through (0.4, 2), (0.5, -3), (0.6, 1) is at 0.5 - 0.1 / 6 m.
  load_peaks(arc, {0.0, 1.0, 3.0, 1.0, 2.0, -3.0, 1.0}, 2.5, peaks);
  ASSERT_EQ(peaks.size(), 2u);
  EXPECT_NEAR(peaks[0].arc, 0.2, 1e-12);
  EXPECT_DOUBLE_EQ(peaks[0].load, 3.0);
  EXPECT_NEAR(peaks[1].arc, 0.5 - 0.1 / 6.0, 1e-12);
  EXPECT_DOUBLE_EQ(peaks[1].load, -3.0);  // signed: the side it presses from
  // Below the threshold: none; an end station: at its own arc.
  load_peaks(arc, {0.0, 1.0, 3.0, 1.0, 2.0, -3.0, 1.0}, 3.5, peaks);
  EXPECT_TRUE(peaks.empty());
  load_peaks(arc, {4.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0}, 2.0, peaks);
  ASSERT_EQ(peaks.size(), 1u);
  EXPECT_DOUBLE_EQ(peaks[0].arc, 0.0);
}

TEST(ContactVelocity, KeepsThePressingPointStillInTheWorld) {
  // A straight body along -x from the head, stations 0.1 m apart. The peak moves 1 cm toward the
  // tail in 0.5 s while the shape stays: the body slid 1 cm forward past the obstacle, 0.02 m/s.
  std::vector<Eigen::Vector3d> points;
  std::vector<double> arcs;
  for (int i = 0; i < 8; ++i) {
    points.emplace_back(-0.1 * i, 0.0, 0.0);
    arcs.push_back(0.1 * i);
  }
  Eigen::Vector2d v;
  ASSERT_EQ(contact_velocity(points, arcs, {{0.30, 3.0}}, points, arcs, {{0.31, 3.0}}, 0.05, 0.5, v), 1);
  EXPECT_NEAR(v.x(), 0.02, 1e-12);
  EXPECT_NEAR(v.y(), 0.0, 1e-12);
  // A peak on the other side, or beyond the gate, continues nothing.
  EXPECT_EQ(contact_velocity(points, arcs, {{0.30, 3.0}}, points, arcs, {{0.31, -3.0}}, 0.05, 0.5, v), 0);
  EXPECT_EQ(v, Eigen::Vector2d::Zero());
  EXPECT_EQ(contact_velocity(points, arcs, {{0.30, 3.0}}, points, arcs, {{0.31, 3.0}}, 0.005, 0.5, v), 0);
  // Two continued: their mean (the second says 0.04 m/s).
  ASSERT_EQ(contact_velocity(points, arcs, {{0.30, 3.0}, {0.60, -4.0}}, points, arcs, {{0.31, 3.0}, {0.62, -4.0}}, 0.05,
                             0.5, v),
            2);
  EXPECT_NEAR(v.x(), 0.03, 1e-12);
  // The shape changes under a still peak: the station at 0.3 m swings from (-0.3, 0) to (-0.29, 0.05)
  // relative to the head while it presses the obstacle, so the head moved by (-0.01, -0.05) m in 0.5 s.
  std::vector<Eigen::Vector3d> bent = points;
  bent[3] = {-0.29, 0.05, 0.0};
  std::vector<double> bent_arcs = arcs;
  for (std::size_t i = 1; i < bent.size(); ++i) bent_arcs[i] = bent_arcs[i - 1] + (bent[i] - bent[i - 1]).norm();
  ASSERT_EQ(contact_velocity(points, arcs, {{0.30, 3.0}}, bent, bent_arcs, {{bent_arcs[3], 3.0}}, 0.05, 0.5, v), 1);
  EXPECT_NEAR(v.x(), -0.02, 1e-9);
  EXPECT_NEAR(v.y(), -0.1, 1e-9);
  // No time, or no last sample: nothing.
  EXPECT_EQ(contact_velocity(points, arcs, {{0.30, 3.0}}, points, arcs, {{0.31, 3.0}}, 0.05, 0.0, v), 0);
  EXPECT_EQ(contact_velocity({}, {}, {}, points, arcs, {{0.31, 3.0}}, 0.05, 0.5, v), 0);
}

namespace {

/// A serpentine body of 8 links in a channel of pegs on isotropic ground (friction ratio 1, the
/// bare board): link i at angle 0.6 sin(0.8 i) to x, every link moving along itself at 0.1 m/s in
/// the world (the no-side-slip motion a channel forces), so relative to the head's origin at
/// 0.1 (t_i - t_0); the head's velocity is 0.1 t_0. Each link held across by `held` x n n^T
/// (held_slide's row) or not at all.
std::vector<BalanceContact> channel(double held) {
  std::vector<BalanceContact> cs;
  const Eigen::Vector2d head_axis(std::cos(0.0), std::sin(0.0));
  for (int i = 0; i < 8; ++i) {
    const double a = 0.6 * std::sin(0.8 * i);
    const Eigen::Vector2d t(std::cos(a), std::sin(a)), n(-t.y(), t.x());
    cs.push_back({t, false, held * n * n.transpose(), 0.1 * (t - head_axis)});
  }
  return cs;
}

}  // namespace

// held_slide's closed form: in a channel the body slides along itself at the wave's speed. On
// isotropic ground the friction balance alone cannot see that (friction resists along as much
// as across, so the head barely moves); the held rows give the wave's speed, to within the
// friction they are weighed against (the default weight 50), exactly as the weight grows.
TEST(BalanceVelocity, ABodyHeldAcrossInAChannelSlidesAlongItselfAtTheWavesSpeed) {
  const Eigen::Vector2d wave(0.1, 0.0);  // the head link's 0.1 m/s along its own axis
  for (const auto law : {FrictionLaw::kPerAxis, FrictionLaw::kCoulomb}) {
    const Eigen::Vector2d alone = balance_velocity(channel(0.0), 1.0, law);
    EXPECT_GT((alone - wave).norm(), 0.5 * wave.norm()) << "friction alone: " << alone.transpose();
    const Eigen::Vector2d held = balance_velocity(channel(50.0), 1.0, law);
    EXPECT_LT((held - wave).norm(), 0.2 * wave.norm()) << "held_weight 50: " << held.transpose();
    const Eigen::Vector2d rigid = balance_velocity(channel(5000.0), 1.0, law);
    EXPECT_LT((rigid - wave).norm(), 0.01 * wave.norm()) << "held_weight 5000: " << rigid.transpose();
  }
}

// A link held across and free along: on a straight body (links along x) one held link sets the
// head's sideways velocity (that link does not slip across) and leaves the along one to the
// friction (per_axis: minus the median of the along components, as without it). held_stance's
// row (the identity) holds the link in the world: the head moves so that link stands still.
TEST(BalanceVelocity, AHeldLinkIsFixedAcrossAndFreeAlongAStanceLinkFixedInTheWorld) {
  const std::vector<BalanceContact> straight = straight_body();
  // Free: medians, x 0.03 and y 0.02.
  const Eigen::Vector2d free = balance_velocity(straight, 3.0, FrictionLaw::kPerAxis);
  EXPECT_NEAR(free.y(), -0.02, 1e-3);
  // Link 2 (relative velocity 0.20, 0.30) held across: y is its -0.30, x still the median's -0.03.
  auto slide = straight;
  slide[2].held = 5000.0 * Eigen::Vector2d::UnitY() * Eigen::Vector2d::UnitY().transpose();
  const Eigen::Vector2d v = balance_velocity(slide, 3.0, FrictionLaw::kPerAxis);
  EXPECT_NEAR(v.x(), -0.03, 1e-3) << "free along";
  EXPECT_NEAR(v.y(), -0.30, 1e-3) << "held across";
  // The same link in stance: it does not move in the world, so the head moves at -(0.20, 0.30).
  auto stance = straight;
  stance[2].held = 5000.0 * Eigen::Matrix2d::Identity();
  const Eigen::Vector2d s = balance_velocity(stance, 3.0, FrictionLaw::kPerAxis);
  EXPECT_NEAR((s + straight[2].velocity).norm(), 0.0, 1e-3) << s.transpose();
  // A lifted link keeps its held row and loses its friction: the same when every other one is held.
  stance[2].lifted = true;
  EXPECT_NEAR((balance_velocity(stance, 3.0, FrictionLaw::kPerAxis) + straight[2].velocity).norm(), 0.0, 1e-3);
}
