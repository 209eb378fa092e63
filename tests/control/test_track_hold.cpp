// The track hold against hand-derived cases: the reference starts at the
// body, moves with the command; a body off the track to the side and in
// heading is steered back by the gains, clamped to the largest
// corrections; an offset along the track asks nothing; a correction is held
// between updates; a zero command drops the reference.
#include <gtest/gtest.h>

#include <cmath>

#include "leggo/control/track_hold.hpp"
#include "planar_estimate.hpp"

namespace leggo::control {
namespace {

constexpr double kDt = 1.0 / 800.0;

TrackHoldParams gains() {
  TrackHoldParams p;
  p.heading_gain = 1.0;
  p.cross_track_gain = 0.5;
  p.max_yaw_rate = 0.2;
  p.max_lateral_speed = 0.1;
  p.update_interval = 0.1;
  return p;
}

BodyEstimate at(double x, double y, double heading) { return test::planarEstimate(x, y, heading); }

TEST(TrackHold, OnTheTrackNothingIsCorrected) {
  TrackHoldData d;
  const trajectory::Twist cmd{0.5, 0.0, 0.0};
  // The reference starts at the body (heading 0.3 rad) and the body walks
  // exactly what is commanded: nothing to correct, tick after tick.
  for (int k = 0; k < 800; ++k) {
    const double s = 0.5 * k * kDt;
    const trajectory::Twist out = holdTrack(gains(), d, at(1.0 + s * std::cos(0.3), 2.0 + s * std::sin(0.3), 0.3), cmd, 1.0, kDt);
    EXPECT_NEAR(out.vx, 0.5, 1e-9);
    EXPECT_NEAR(out.vy, 0.0, 1e-9);
    EXPECT_NEAR(out.wz, 0.0, 1e-9);
  }
}

TEST(TrackHold, SidewaysAndHeadingErrorsAreSteeredBackByTheGains) {
  const TrackHoldParams p = gains();
  TrackHoldData d;
  const trajectory::Twist cmd{0.5, 0.0, 0.0};
  holdTrack(p, d, at(0.0, 0.0, 0.0), cmd, 1.0, kDt);  // the track: the x axis, heading 0
  // 1.5 m along (dropped), 4 cm to the left, turned 0.05 rad to the left.
  // Its correction: 0.5/s × 0.04 m = 0.02 m/s to the right (world −y),
  // which in the body frame turned by 0.05 rad is (−0.02 sin 0.05, −0.02 cos 0.05);
  // yaw rate 1/s × −0.05 rad.
  d.since_update = p.update_interval;  // due
  const trajectory::Twist out = holdTrack(p, d, at(1.5, 0.04, 0.05), cmd, 1.0, kDt);
  EXPECT_NEAR(d.cross_track, 0.04, 1e-3);  // the reference moved a tick (0.6 mm) along x
  EXPECT_NEAR(out.vx, 0.5 - 0.02 * std::sin(0.05), 1e-6);
  EXPECT_NEAR(out.vy, -0.02 * std::cos(0.05), 1e-6);
  EXPECT_NEAR(out.wz, -0.05, 1e-9);
}

TEST(TrackHold, LargeErrorsAskTheLargestCorrectionAndTheTrackStays) {
  const TrackHoldParams p = gains();
  TrackHoldData d;
  const trajectory::Twist cmd{0.3, 0.0, 0.0};
  holdTrack(p, d, at(0.0, 0.0, 0.0), cmd, 1.0, kDt);
  d.since_update = p.update_interval;
  // A kick: 1 m to the right, turned 0.5 rad right.
  const trajectory::Twist out = holdTrack(p, d, at(0.0, -1.0, -0.5), cmd, 1.0, kDt);
  EXPECT_NEAR(std::hypot(out.vx - cmd.vx, out.vy), p.max_lateral_speed, 1e-9);
  EXPECT_NEAR(out.wz, p.max_yaw_rate, 1e-9);
  // The reference did not move to meet the body: still the x axis, heading 0.
  EXPECT_NEAR(d.y, 0.0, 1e-12);
  EXPECT_NEAR(d.heading, 0.0, 1e-12);
}

TEST(TrackHold, TheCorrectionIsHeldBetweenUpdatesAndDroppedWithTheCommand) {
  const TrackHoldParams p = gains();
  TrackHoldData d;
  const trajectory::Twist cmd{0.3, 0.0, 0.0};
  holdTrack(p, d, at(0.0, 0.0, 0.0), cmd, 1.0, kDt);
  // Turned 0.1 rad just after the first update: nothing until the next one.
  int first_change = -1;
  for (int k = 1; k < 200 && first_change < 0; ++k) {
    if (holdTrack(p, d, at(0.3 * k * kDt, 0.0, 0.1), cmd, 1.0, kDt).wz != 0.0) first_change = k;
  }
  EXPECT_EQ(first_change, static_cast<int>(std::lround(p.update_interval / kDt)));
  // A zero command: unchanged, and the reference is gone.
  const trajectory::Twist stop = holdTrack(p, d, at(1.0, 0.0, 0.1), trajectory::Twist{}, 1.0, kDt);
  EXPECT_TRUE(stop.isZero());
  EXPECT_FALSE(d.active);
}

TEST(TrackHold, TheReferenceTurnsWithTheCommandAsTheLimitsScaleIt) {
  const TrackHoldParams p = gains();
  TrackHoldData d;
  // 0.2 rad/s commanded, half of it let through, for 1 s: the reference
  // heading is 0.1 rad; a body that turned as much is on it.
  const trajectory::Twist cmd{0.0, 0.0, 0.2};
  for (int k = 0; k <= 800; ++k) holdTrack(p, d, at(0.0, 0.0, 0.1 * k * kDt), cmd, 0.5, kDt);
  EXPECT_NEAR(d.heading, 0.1, 1e-9);
  EXPECT_NEAR(d.heading_error, 0.0, 1e-9);
}

}  // namespace
}  // namespace leggo::control
