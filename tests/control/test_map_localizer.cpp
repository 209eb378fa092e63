// The map -> odom fusion against cases built here: a body whose odometry is
// off the map by a known transform, seen by a SLAM late by 0.2 s while it
// walks and turns (the transform recovered exactly, the latency costing
// nothing); the transform's covariance against finite differences of the
// frames' own algebra, written out here; two corrections weighed equally;
// every refusal counted with nothing changed; the drift grown by the motion
// (against the closed form) and, standing, the SLAM's headings averaged (their
// mean, computed here); and no allocation.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "leggo/control/map_localizer.hpp"
#include "leggo/diagnostics/alloc_counter.hpp"
#include "planar_estimate.hpp"

namespace leggo::control {
namespace {

constexpr double kDt = 1.0 / 800.0;

MapLocalizerParams params() {
  MapLocalizerParams p;
  p.enabled = true;
  p.max_latency = 0.3;
  p.max_future = 0.05;
  p.max_jump = 2.0;
  p.position_drift = 0.03;
  p.yaw_drift = 0.003;
  p.turn_drift = 0.01;
  p.gyro_drift = 4e-5;
  return p;
}

BodyEstimate odom(double x, double y, double heading) { return test::planarEstimate(x, y, heading); }

// The odometry's walk: an arc at 0.5 m/s turning at 0.1 rad/s.
Eigen::Vector3d odomPose(double t) {
  const double r = 0.5 / 0.1, a = 0.1 * t;
  return {r * std::sin(a), r * (1.0 - std::cos(a)), a};
}

// The map pose of an odometry pose through T = (tx, ty, θ): written out here.
Eigen::Vector3d throughT(const Eigen::Vector3d& T, const Eigen::Vector3d& o) {
  const double c = std::cos(T.z()), s = std::sin(T.z());
  return {T.x() + c * o.x() - s * o.y(), T.y() + s * o.x() + c * o.y(), o.z() + T.z()};
}

PoseCorrection seen(double stamp, const Eigen::Vector3d& map, double sigma = 0.01) {
  PoseCorrection c;
  c.stamp = stamp;
  c.x = map.x();
  c.y = map.y();
  c.yaw = map.z();
  c.covariance = Eigen::Vector3d(sigma * sigma, sigma * sigma, 1e-4 * sigma * sigma).asDiagonal();
  return c;
}

TEST(MapLocalizer, RecoversTheOdometrysOffsetFromLateCorrectionsWhileWalking) {
  const Eigen::Vector3d T(1.5, -0.7, 0.12);  // the odometry's drift, to be found
  MapLocalizerData d;
  // Started with no transform: the first correction sets it, the rest refine.
  for (int k = 0; k <= 8000; ++k) {
    const double t = k * kDt;
    const Eigen::Vector3d o = odomPose(t);
    recordOdometry(params(), d, t, odom(o.x(), o.y(), o.z()));
    // A pose every 0.5 s, of the body 0.2 s before (between two ticks: 0.2004 s).
    if (k % 400 == 0 && t > 0.3) {
      const double stamp = t - 0.2004;
      EXPECT_EQ(fuseCorrection(params(), d, seen(stamp, throughT(T, odomPose(stamp))), t), CorrectionResult::Fused);
    }
  }
  // Interpolating the odometry between ticks is exact to second order in the
  // tick: the transform is found to well under a millimetre.
  EXPECT_NEAR(d.transform.x(), T.x(), 1e-5);
  EXPECT_NEAR(d.transform.y(), T.y(), 1e-5);
  EXPECT_NEAR(d.transform.z(), T.z(), 1e-6);
  const Eigen::Vector3d o = odomPose(10.0);
  const BodyEstimate m = inMap(d, odom(o.x(), o.y(), o.z()));
  const Eigen::Vector3d truth = throughT(T, o);
  EXPECT_NEAR(m.position.x(), truth.x(), 1e-4);
  EXPECT_NEAR(m.position.y(), truth.y(), 1e-4);
  EXPECT_NEAR(m.position.z(), 0.39, 1e-12);  // height is the odometry's
  EXPECT_EQ(d.counts[static_cast<std::size_t>(CorrectionResult::Fused)], 20);
}

TEST(MapLocalizer, ACorrectionSetAgainstTheOdometryNowWouldBeOffByTheLatency) {
  // The same late pose fused against the newest odometry (stamp = now):
  // off by what the body walked in 0.2 s, 0.1 m — what the history saves.
  MapLocalizerData late, now;
  for (int k = 0; k <= 800; ++k) {
    const Eigen::Vector3d o = odomPose(k * kDt);
    recordOdometry(params(), late, k * kDt, odom(o.x(), o.y(), o.z()));
    recordOdometry(params(), now, k * kDt, odom(o.x(), o.y(), o.z()));
  }
  const Eigen::Vector3d then = odomPose(0.8);  // the map is the odometry: T = 0
  fuseCorrection(params(), late, seen(0.8, then), 1.0);
  fuseCorrection(params(), now, seen(1.0, then), 1.0);
  EXPECT_LT(late.transform.head<2>().norm(), 1e-9);
  EXPECT_NEAR(now.transform.head<2>().norm(), 0.1, 0.005);
}

TEST(MapLocalizer, TheTransformsCovarianceIsTheCorrectionsThroughTheFramesJacobian) {
  // A first correction sets T with covariance J Σ Jᵀ, J = ∂T/∂(map pose) at
  // a fixed odometry pose. J by central differences of the algebra above:
  // T(map) = (map_xy − R(map_ψ − o_ψ) o_xy, map_ψ − o_ψ).
  const Eigen::Vector3d o(30.0, -12.0, 0.4), map(31.0, -10.0, 0.55);
  const auto transformOf = [&](const Eigen::Vector3d& m) {
    const double th = m.z() - o.z(), c = std::cos(th), s = std::sin(th);
    return Eigen::Vector3d(m.x() - (c * o.x() - s * o.y()), m.y() - (s * o.x() + c * o.y()), th);
  };
  Eigen::Matrix3d J;
  for (int i = 0; i < 3; ++i) {
    Eigen::Vector3d h = Eigen::Vector3d::Zero();
    h[i] = 1e-6;
    J.col(i) = (transformOf(map + h) - transformOf(map - h)) / 2e-6;
  }
  MapLocalizerData d;
  recordOdometry(params(), d, 0.0, odom(o.x(), o.y(), o.z()));
  PoseCorrection c = seen(0.0, map);
  c.covariance << 4e-4, 1e-5, 0.0, 1e-5, 9e-4, 2e-6, 0.0, 2e-6, 1e-5;
  ASSERT_EQ(fuseCorrection(params(), d, c, 0.0), CorrectionResult::Fused);
  const Eigen::Matrix3d expected = J * c.covariance * J.transpose();
  EXPECT_LT((d.P - expected).cwiseAbs().maxCoeff(), 1e-7 * expected.cwiseAbs().maxCoeff());
  EXPECT_LT((d.transform - transformOf(map)).norm(), 1e-12);
}

TEST(MapLocalizer, TwoEquallySureCorrectionsAreWeighedEqually) {
  // At the odometry's origin, a known transform with a covariance of 1 m²
  // and two corrections 2 cm apart with the same small covariance: the
  // Kalman weights make it their mean, to the share the prior keeps.
  MapLocalizerData d;
  recordOdometry(params(), d, 0.0, odom(0.0, 0.0, 0.0));
  setMapTransform(d, odom(0.0, 0.0, 0.0), {0.0, 0.0, 0.0}, Eigen::Matrix3d::Identity());
  fuseCorrection(params(), d, seen(0.0, {1.00, 0.0, 0.0}), 0.0);
  fuseCorrection(params(), d, seen(0.0, {1.02, 0.0, 0.0}), 0.0);
  // In information form, (0 / 1 + z₁ / σ² + z₂ / σ²) / (1 / 1 + 2 / σ²):
  // the mean 1.01 shrunk towards the prior's 0 by σ² / (2 + σ²).
  const double prior_share = 1e-4 / (2.0 + 1e-4);
  EXPECT_NEAR(d.transform.x(), (1.0 - prior_share) * 1.01, 1e-9);
  EXPECT_NEAR(d.transform.y(), 0.0, 1e-12);
}

TEST(MapLocalizer, TheDriftGrowsWithTheDistanceWalkedAndTheAngleTurnedNotTheTime) {
  MapLocalizerData d;
  recordOdometry(params(), d, 0.0, odom(0.0, 0.0, 0.0));
  setMapTransform(d, odom(0.0, 0.0, 0.0), {0.0, 0.0, 0.0}, Eigen::Matrix3d::Zero());
  // 100 s standing, the estimate jittering by a millimetre and a milliradian
  // from tick to tick: only the gyro's term grows, q_gyro² · 100 s.
  int k = 1;
  for (; k <= 80000; ++k) {
    const double jitter = (k % 2 == 0 ? 1.0 : -1.0) * 1e-3;
    recordOdometry(params(), d, k * kDt, odom(jitter, -jitter, jitter));
  }
  const MapLocalizerParams p = params();
  EXPECT_EQ(d.P(0, 0), 0.0);
  EXPECT_NEAR(d.P(2, 2), p.gyro_drift * p.gyro_drift * 100.0, 1e-12);
  // Then 10 m straight at 0.5 m/s, and a quarter turn on the spot in 5 s.
  const double t0 = k * kDt;
  for (int n = 1; n <= 16000; ++n) recordOdometry(params(), d, t0 + n * kDt, odom(0.5 * n * kDt, 0.0, 0.0));
  const double t1 = t0 + 16000 * kDt;
  for (int n = 1; n <= 4000; ++n) {
    recordOdometry(params(), d, t1 + n * kDt, odom(10.0, 0.0, 0.5 * std::numbers::pi * n / 4000.0));
  }
  const double walked = 10.0, turned = 0.5 * std::numbers::pi, standing = 100.0, moving = 25.0;
  // Counted in steps of a centimetre or a hundredth of a radian: within one
  // step of the closed form.
  EXPECT_NEAR(d.P(0, 0), p.position_drift * p.position_drift * walked, p.position_drift * p.position_drift * 0.01);
  EXPECT_NEAR(d.P(1, 1), d.P(0, 0), 1e-15);
  const double yaw = p.yaw_drift * p.yaw_drift * walked + p.turn_drift * p.turn_drift * turned +
                     p.gyro_drift * p.gyro_drift * (standing + moving);
  EXPECT_NEAR(d.P(2, 2), yaw, p.turn_drift * p.turn_drift * 0.01 + p.yaw_drift * p.yaw_drift * 0.01);
}

TEST(MapLocalizer, StandingItAveragesTheHeadingsItIsGiven) {
  // Ten poses a second apart from a SLAM whose heading jitters, the robot
  // standing: the transform's heading is their mean (computed here), to the
  // share the gyro's drift over those ten seconds takes from the first ones.
  MapLocalizerData d;
  const double yaws[10] = {0.0021, -0.0013, 0.0008, 0.0030, -0.0025, 0.0004, 0.0011, -0.0007, 0.0019, -0.0002};
  double mean = 0.0;
  for (double y : yaws) mean += y / 10.0;
  const double sigma = 0.002;
  for (int k = 0; k <= 8000; ++k) {
    const double t = k * kDt;
    recordOdometry(params(), d, t, odom(0.0, 0.0, 0.0));
    if (k % 800 == 0 && k < 8000) {
      PoseCorrection c = seen(t, {0.0, 0.0, yaws[k / 800]});
      c.covariance(2, 2) = sigma * sigma;
      ASSERT_EQ(fuseCorrection(params(), d, c, t), CorrectionResult::Fused);
    }
  }
  // The gyro's drift over 10 s (1.6e-8 rad²) against a reading's 4e-6: the
  // weights differ from equal by under half a percent.
  EXPECT_NEAR(d.transform.z(), mean, 2e-5);
  EXPECT_NEAR(d.P(2, 2), sigma * sigma / 10.0 + params().gyro_drift * params().gyro_drift * 1.0, 0.02 * sigma * sigma / 10.0);
}

TEST(MapLocalizer, RefusesAndCountsWhatItCannotTrustAndKeepsTheTransform) {
  MapLocalizerData d;
  for (int k = 0; k <= 800; ++k) recordOdometry(params(), d, k * kDt, odom(0.5 * k * kDt, 0.0, 0.0));
  setMapTransform(d, odom(0.5, 0.0, 0.0), {0.5, 0.0, 0.0}, 1e-4 * Eigen::Matrix3d::Identity());
  const Eigen::Vector3d before = d.transform;
  const double now = 1.0, nan = std::numeric_limits<double>::quiet_NaN();
  const Eigen::Vector3d here(0.45, 0.0, 0.0);  // the body at t = 0.9
  PoseCorrection c = seen(0.9, here);
  c.x = nan;
  EXPECT_EQ(fuseCorrection(params(), d, c, now), CorrectionResult::NotFinite);
  c = seen(0.9, here);
  c.covariance(2, 2) = -1e-4;
  EXPECT_EQ(fuseCorrection(params(), d, c, now), CorrectionResult::NotPositiveDefinite);
  c = seen(0.9, here);
  c.covariance(0, 1) = 1e-5;  // not symmetric
  EXPECT_EQ(fuseCorrection(params(), d, c, now), CorrectionResult::NotPositiveDefinite);
  EXPECT_EQ(fuseCorrection(params(), d, seen(1.2, here), now), CorrectionResult::FromTheFuture);
  EXPECT_EQ(fuseCorrection(params(), d, seen(0.6, here), now), CorrectionResult::TooOld);   // beyond max_latency
  EXPECT_EQ(fuseCorrection(params(), d, seen(0.9, {10.45, 0.0, 0.0}), now), CorrectionResult::Jump);
  MapLocalizerParams off = params();
  off.enabled = false;
  EXPECT_EQ(fuseCorrection(off, d, seen(0.9, here), now), CorrectionResult::Disabled);
  EXPECT_EQ(d.transform, before);
  for (const auto r : {CorrectionResult::NotFinite, CorrectionResult::FromTheFuture, CorrectionResult::TooOld,
                       CorrectionResult::Jump, CorrectionResult::Disabled}) {
    EXPECT_EQ(d.counts[static_cast<std::size_t>(r)], 1) << toString(r);
  }
  EXPECT_EQ(d.counts[static_cast<std::size_t>(CorrectionResult::NotPositiveDefinite)], 2);
  EXPECT_EQ(d.counts[static_cast<std::size_t>(CorrectionResult::Fused)], 0);
  // Older than the history itself (a long max_latency).
  MapLocalizerParams patient = params();
  patient.max_latency = 100.0;
  EXPECT_EQ(fuseCorrection(patient, d, seen(-1.0, here), now), CorrectionResult::TooOld);
}

TEST(MapLocalizer, WithoutATransformTheMapPoseIsTheOdometry) {
  MapLocalizerData d;
  const BodyEstimate e = odom(3.0, -2.0, 0.7);
  const BodyEstimate m = inMap(d, e);
  EXPECT_EQ(m.position, e.position);
  EXPECT_EQ(m.orientation.coeffs(), e.orientation.coeffs());
}

TEST(MapLocalizer, ATickAndACorrectionAllocateNothing) {
  MapLocalizerData d;
  const diagnostics::AllocationCounter counter;
  for (int k = 0; k <= 16000; ++k) {  // past the history's length: the ring wraps
    const double t = k * kDt;
    const Eigen::Vector3d o = odomPose(t);
    recordOdometry(params(), d, t, odom(o.x(), o.y(), o.z()));
    if (k % 400 == 0 && t > 0.3) fuseCorrection(params(), d, seen(t - 0.2, odomPose(t - 0.2)), t);
  }
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_EQ(d.count, MapLocalizerData::kHistory);
  EXPECT_GT(d.counts[static_cast<std::size_t>(CorrectionResult::Fused)], 30);
}

}  // namespace
}  // namespace leggo::control
