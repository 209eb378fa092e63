// The path follower against cases derived by hand (the carrot, the speed
// limits at a turn and before the goal, the heading, arrival) and against a
// kinematic plant integrated here: a holonomic body that walks exactly the
// twist asked, from an offset start, round a path with bends and a loop
// that crosses itself. The refusals of setPath, and no allocation.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "leggo/control/path_follower.hpp"
#include "leggo/diagnostics/alloc_counter.hpp"
#include "planar_estimate.hpp"

namespace leggo::control {
namespace {

constexpr double kDt = 1.0 / 800.0;
constexpr double kPi = std::numbers::pi;

PathFollowerParams params() {
  PathFollowerParams p;
  p.lookahead = 1.0;
  p.max_lateral_acceleration = 0.3;
  p.max_yaw_rate = 0.5;
  p.heading_gain = 1.0;
  p.goal_deceleration = 0.25;
  p.heading_tolerance = 0.05;
  p.update_interval = 0.1;
  return p;
}

BodyEstimate at(double x, double y, double heading) { return test::planarEstimate(x, y, heading); }

PathFollowerData following(std::vector<Waypoint> points, double speed = 0.5, double tolerance = 0.2) {
  PathFollowerData d;
  EXPECT_EQ(setPath(d, points, speed, tolerance), PathError::None);
  return d;
}

TEST(PathFollower, WalksTowardsTheCarrotOneLookaheadAlong) {
  // The x axis to x = 20; the body at (2, 0.5) facing +x. Its nearest point
  // is (2, 0), the carrot (3, 0): the velocity points along (1, −0.5) at
  // the path's speed (no turn ahead, the goal 18 m off).
  PathFollowerData d = following({{0, 0}, {20, 0}});
  const trajectory::Twist t = followPath(params(), d, at(2.0, 0.5, 0.0), kDt);
  const double n = std::hypot(1.0, 0.5);
  EXPECT_NEAR(t.vx, 0.5 / n, 1e-12);
  EXPECT_NEAR(t.vy, -0.25 / n, 1e-12);
  EXPECT_NEAR(t.wz, 0.0, 1e-12);
  EXPECT_NEAR(d.cross_track, 0.5, 1e-12);
  EXPECT_NEAR(d.along, 2.0, 1e-12);
  // The same in a body turned by 0.3 rad: the world velocity is turned back
  // into its frame, and the heading error asks 0.3 rad × 1/s of yaw rate.
  PathFollowerData e = following({{0, 0}, {20, 0}});
  const trajectory::Twist u = followPath(params(), e, at(2.0, 0.5, 0.3), kDt);
  const double wx = 0.5 / n, wy = -0.25 / n;
  EXPECT_NEAR(u.vx, std::cos(0.3) * wx + std::sin(0.3) * wy, 1e-12);
  EXPECT_NEAR(u.vy, -std::sin(0.3) * wx + std::cos(0.3) * wy, 1e-12);
  EXPECT_NEAR(u.wz, -0.3, 1e-12);
}

TEST(PathFollower, SlowsWhereThePathTurnsAndBeforeTheGoal) {
  // A left turn of 90° half a lookahead ahead: κ = (π/2) / 1 m, so
  // v = min(0.5, √(0.3 / κ), 0.5 / κ) = 0.5 / κ = 0.318 m/s.
  PathFollowerData d = following({{0, 0}, {5, 0}, {5, 10}});
  const trajectory::Twist t = followPath(params(), d, at(4.5, 0.0, 0.0), kDt);
  const double kappa = (kPi / 2.0) / 1.0;
  EXPECT_NEAR(std::hypot(t.vx, t.vy), std::min({0.5, std::sqrt(0.3 / kappa), 0.5 / kappa}), 1e-12);
  // The carrot is round the corner, at (5, 0.5): the heading there is +y,
  // and the yaw rate saturates at the largest.
  EXPECT_NEAR(std::atan2(t.vy, t.vx), std::atan2(0.5, 0.5), 1e-12);
  EXPECT_NEAR(t.wz, 0.5, 1e-12);
  // 0.5 m before the goal on a straight: v = √(2 × 0.25 × 0.5) = 0.5 … at
  // 0.3 m, √0.15 = 0.387 m/s.
  PathFollowerData g = following({{0, 0}, {10, 0}});
  const trajectory::Twist near = followPath(params(), g, at(9.7, 0.0, 0.0), kDt);
  EXPECT_NEAR(near.vx, std::sqrt(2.0 * 0.25 * 0.3), 1e-12);
}

TEST(PathFollower, ArrivesWithinTheToleranceOnceNoLongerClosingIn) {
  PathFollowerData d = following({{0, 0}, {10, 0}});
  // 0.16 m from the goal, inside the tolerance, but closing in (0.3 m off
  // the update before): it walks on towards the point.
  followPath(params(), d, at(9.7, 0.0, 0.0), kDt);
  d.since_update = 1.0;  // due
  EXPECT_GT(followPath(params(), d, at(9.85, 0.05, 0.0), kDt).vx, 0.0);
  EXPECT_FALSE(d.arrived);
  // No closer at the next update: there.
  d.since_update = 1.0;
  EXPECT_TRUE(followPath(params(), d, at(9.85, 0.05, 0.0), kDt).isZero());
  EXPECT_TRUE(d.arrived);
  EXPECT_FALSE(d.active);
  EXPECT_TRUE(followPath(params(), d, at(9.85, 0.05, 0.0), kDt).isZero());
  // On the point (within 1 cm) it is there at once.
  PathFollowerData on = following({{0, 0}, {10, 0}});
  EXPECT_TRUE(followPath(params(), on, at(9.995, 0.0, 0.0), kDt).isZero());
  EXPECT_TRUE(on.arrived);
}

TEST(PathFollower, TurnsInPlaceToTheGoalsHeadingThenArrives) {
  // On the goal 0.4 rad from its heading: no speed, 0.4 rad/s.
  PathFollowerData h = following({{0, 0}, {10, 0, 0.6, true}});
  const trajectory::Twist turn = followPath(params(), h, at(9.995, 0.0, 0.2), kDt);
  EXPECT_EQ(turn.vx, 0.0);
  EXPECT_EQ(turn.vy, 0.0);
  EXPECT_NEAR(turn.wz, 0.4, 1e-12);
  EXPECT_FALSE(h.arrived);
  h.since_update = 1.0;  // due, turned to within the heading tolerance
  EXPECT_TRUE(followPath(params(), h, at(9.995, 0.0, 0.58), kDt).isZero());
  EXPECT_TRUE(h.arrived);
}

TEST(PathFollower, HoldsItsTwistBetweenUpdates) {
  PathFollowerData d = following({{0, 0}, {20, 0}});
  const trajectory::Twist first = followPath(params(), d, at(2.0, 0.5, 0.0), kDt);
  // Moved 0.2 m sideways but within the interval: the same twist.
  const trajectory::Twist held = followPath(params(), d, at(2.0, 0.3, 0.0), kDt);
  EXPECT_EQ(held.vy, first.vy);
  for (int k = 0; k < 80; ++k) followPath(params(), d, at(2.0, 0.3, 0.0), kDt);
  EXPECT_GT(followPath(params(), d, at(2.0, 0.3, 0.0), kDt).vy, first.vy);  // updated: less sideways
}

// A holonomic body walking the asked twist exactly (world frame), until arrival or `seconds`.
struct Walk {
  double max_cross_track = 0.0, time = 0.0;
  bool arrived = false;
  double x = 0.0, y = 0.0, heading = 0.0;
};
Walk walk(PathFollowerData& d, double x, double y, double heading, double seconds, double settle_after) {
  Walk w{0.0, 0.0, false, x, y, heading};
  for (double t = 0.0; t < seconds && !w.arrived; t += kDt) {
    const trajectory::Twist tw = followPath(params(), d, at(w.x, w.y, w.heading), kDt);
    const double c = std::cos(w.heading), s = std::sin(w.heading);
    w.x += (c * tw.vx - s * tw.vy) * kDt;
    w.y += (s * tw.vx + c * tw.vy) * kDt;
    w.heading += tw.wz * kDt;
    if (t > settle_after) w.max_cross_track = std::max(w.max_cross_track, std::abs(d.cross_track));
    w.arrived = d.arrived;
    w.time = t;
  }
  return w;
}

TEST(PathFollower, AKinematicBodyConvergesToThePathAndArrives) {
  // Straight 20 m, the body starting 1 m to its left and turned 0.5 rad.
  // Pointing at the carrot, a small offset e decays as ė = −v e / L: with a
  // time constant of L / v = 2 s, after 10 s it is within 2 cm.
  PathFollowerData d = following({{0, 0}, {20, 0, 0.0, true}});
  const Walk w = walk(d, 0.0, 1.0, 0.5, 80.0, 10.0);
  EXPECT_TRUE(w.arrived);
  EXPECT_LT(w.max_cross_track, 0.02);
  EXPECT_LT(std::hypot(w.x - 20.0, w.y), 0.2);
  EXPECT_LT(std::abs(w.heading), 0.05);
  // 20 m at 0.5 m/s is 40 s; the slowing before the goal adds about a second.
  EXPECT_GT(w.time, 40.0);
  EXPECT_LT(w.time, 44.0);
}

TEST(PathFollower, RoundBendsTheCornersAreCutByLessThanTheLookahead) {
  PathFollowerData d = following({{0, 0}, {8, 0}, {8, 6}, {14, 12}, {16, 12, 0.0, true}});
  const Walk w = walk(d, 0.0, 0.0, 0.0, 120.0, 0.0);
  EXPECT_TRUE(w.arrived);
  // A carrot one lookahead along cuts a 90° corner by at most L(1 − 1/√2)·…
  // well inside L/2 = 0.5 m.
  EXPECT_LT(w.max_cross_track, 0.5);
  EXPECT_GT(w.max_cross_track, 0.05);  // and it does cut them
}

TEST(PathFollower, APathThatCrossesItselfIsWalkedInItsOrder) {
  // Out along x, a square loop back over the first leg at x = 5, then on to x = 12.
  PathFollowerData d = following({{0, 0}, {8, 0}, {8, 3}, {5, 3}, {5, -3}, {12, -3}});
  double furthest_along = 0.0;
  bool went_round = false;
  Walk w{0.0, 0.0, false, 0.0, 0.0, 0.0};
  for (double t = 0.0; t < 150.0 && !d.arrived; t += kDt) {
    const trajectory::Twist tw = followPath(params(), d, at(w.x, w.y, w.heading), kDt);
    const double c = std::cos(w.heading), s = std::sin(w.heading);
    w.x += (c * tw.vx - s * tw.vy) * kDt;
    w.y += (s * tw.vx + c * tw.vy) * kDt;
    w.heading += tw.wz * kDt;
    EXPECT_GE(d.along, furthest_along - 1e-9);  // never back to an earlier leg
    furthest_along = std::max(furthest_along, d.along);
    went_round = went_round || w.y > 2.5;
  }
  EXPECT_TRUE(d.arrived);
  EXPECT_TRUE(went_round);
  EXPECT_LT(std::hypot(w.x - 12.0, w.y + 3.0), 0.2);
}

TEST(PathFollower, RefusesBadPathsAndKeepsTheOneItHas) {
  PathFollowerData d = following({{0, 0}, {5, 0}});
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(setPath(d, std::vector<Waypoint>{{1, 1}}, 0.5, 0.2), PathError::TooFewPoints);
  EXPECT_EQ(setPath(d, std::vector<Waypoint>{{0, 0}, {nan, 1}}, 0.5, 0.2), PathError::NotFinite);
  EXPECT_EQ(setPath(d, std::vector<Waypoint>{{0, 0}, {1, 1, nan, true}}, 0.5, 0.2), PathError::NotFinite);
  EXPECT_EQ(setPath(d, std::vector<Waypoint>{{0, 0}, {0.0005, 0}}, 0.5, 0.2), PathError::RepeatedPoint);
  EXPECT_EQ(setPath(d, std::vector<Waypoint>{{0, 0}, {1, 0, 3.2, true}}, 0.5, 0.2), PathError::HeadingOutOfRange);
  EXPECT_EQ(setPath(d, std::vector<Waypoint>{{0, 0}, {1, 0}}, 0.0, 0.2), PathError::BadSpeed);
  EXPECT_EQ(setPath(d, std::vector<Waypoint>{{0, 0}, {1, 0}}, 0.5, -1.0), PathError::BadTolerance);
  std::vector<Waypoint> many(PathFollowerData::kCapacity + 1);
  for (std::size_t i = 0; i < many.size(); ++i) many[i].x = 0.01 * static_cast<double>(i);
  EXPECT_EQ(setPath(d, many, 0.5, 0.2), PathError::TooManyPoints);
  EXPECT_STRNE(describe(PathError::TooManyPoints), "");
  ASSERT_EQ(d.points.size(), 2u);  // the path it had
  EXPECT_EQ(d.points[1].x, 5.0);
  EXPECT_TRUE(d.active);
}

TEST(PathFollower, SettingAFullPathAndFollowingItAllocateNothing) {
  PathFollowerData d;
  std::vector<Waypoint> full(PathFollowerData::kCapacity);
  for (std::size_t i = 0; i < full.size(); ++i) full[i].x = 0.025 * static_cast<double>(i);
  const diagnostics::AllocationCounter counter;
  EXPECT_EQ(setPath(d, full, 0.5, 0.2), PathError::None);
  double sum = 0.0;
  for (int k = 0; k < 8000; ++k) sum += followPath(params(), d, at(0.0005 * k, 0.1, 0.0), kDt).vx;
  clearPath(d);
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_GT(sum, 0.0);
  EXPECT_FALSE(d.active);
}

}  // namespace
}  // namespace leggo::control
