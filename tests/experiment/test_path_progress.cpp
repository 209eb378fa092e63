// Progress along the commanded path on synthetic walks, where the answer is
// known by construction: a straight walk, a sideways detour, jitter, an arc,
// a stall and a pause.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "leggo/experiment/path_progress.hpp"

namespace leggo::experiment {
namespace {

constexpr double kDt = 1.0 / 800.0;  // s, one control tick

// Walks `seconds` of `command`, the body at where(t).
template <class Where>
void walk(PathProgress& p, double& t, double seconds, trajectory::Twist command, Where where, double yaw = 0.0) {
  for (const double end = t + seconds; t < end - 1e-9; t += kDt) p.add(kDt, command, where(t), yaw);
}

TEST(PathProgress, AStraightWalkProgressesAsFarAsItWalks) {
  PathProgress p(10.0);
  double t = 0.0;
  walk(p, t, 10.0, {0.5, 0.0, 0.0}, [](double s) { return Eigen::Vector2d(0.4 * s, 0.0); });
  EXPECT_NEAR(p.commanded(), 5.0, 1e-3);
  EXPECT_NEAR(p.progress(), 4.0, 1e-3);  // the body walks 0.4 of the 0.5 m/s asked
  EXPECT_NEAR(p.ratio(), 0.8, 1e-3);
  EXPECT_FALSE(p.stalled());
}

TEST(PathProgress, WalkingSidewaysWhenAskedForwardIsNoProgress) {
  PathProgress p(100.0);
  double t = 0.0;
  // The straight-line distance grows to 5 m; along the path it stays at the start.
  walk(p, t, 10.0, {0.5, 0.0, 0.0}, [](double s) { return Eigen::Vector2d(0.02 * s, 0.5 * s); });
  EXPECT_NEAR(p.progress(), 0.2, 1e-3);
  EXPECT_LT(p.ratio(), 0.05);
}

TEST(PathProgress, JitterAddsNothing) {
  PathProgress p(10.0);
  double t = 0.0;
  // Sideways shaking of ±2 cm at 10 Hz while walking the command exactly.
  walk(p, t, 10.0, {0.3, 0.0, 0.0},
       [](double s) { return Eigen::Vector2d(0.3 * s, 0.02 * std::sin(2.0 * std::numbers::pi * 10.0 * s)); });
  EXPECT_NEAR(p.progress(), 3.0, 2e-3);
  EXPECT_NEAR(p.ratio(), 1.0, 1e-3);
}

TEST(PathProgress, AnArcIsMeasuredAlongItsLength) {
  PathProgress p(10.0);
  double t = 0.0;
  // 0.5 m/s at 0.25 rad/s: a circle of 2 m radius about (0, 2); the body on it, turned with it.
  const double v = 0.5, w = 0.25, r = v / w;
  for (; t < 8.0 - 1e-9; t += kDt) {
    const double a = w * (t + kDt);  // the pose after this tick's command
    p.add(kDt, {v, 0.0, w}, Eigen::Vector2d(r * std::sin(a), r * (1.0 - std::cos(a))), a);
  }
  EXPECT_NEAR(p.commanded(), 4.0, 2e-3);
  EXPECT_NEAR(p.progress(), 4.0, 2e-3);  // along the arc, not the 3.6 m chord
}

TEST(PathProgress, NoProgressWhileAskedToMoveIsAStallAndAPauseIsNot) {
  PathProgress p(4.0);
  double t = 0.0;
  const auto still = [](double) { return Eigen::Vector2d(1.0, 0.0); };
  walk(p, t, 1.0, {}, still);  // standing, not asked to move
  walk(p, t, 1.0, {0.3, 0.0, 0.0}, [](double s) { return Eigen::Vector2d(1.0 + 0.3 * (s - 1.0), 0.0); });
  walk(p, t, 30.0, {}, [](double) { return Eigen::Vector2d(1.3, 0.0); });  // a pause in the command
  EXPECT_FALSE(p.stalled());
  // Asked, not moving: the progress counted last (a kStallStep ago at most,
  // a sixth of a second at 0.3 m/s) started the clock.
  walk(p, t, 3.5, {0.3, 0.0, 0.0}, [](double) { return Eigen::Vector2d(1.3, 0.0); });
  EXPECT_FALSE(p.stalled());
  walk(p, t, 0.7, {0.3, 0.0, 0.0}, [](double) { return Eigen::Vector2d(1.3, 0.0); });
  EXPECT_TRUE(p.stalled());
  EXPECT_GT(p.best(), 0.3 - PathProgress::kStallStep - 0.01);
  EXPECT_LE(p.best(), 0.3 + 1e-9);
}

TEST(PathProgress, NothingBeforeTheCommandFirstAsks) {
  PathProgress p(1.0);
  double t = 0.0;
  walk(p, t, 5.0, {}, [](double) { return Eigen::Vector2d(3.0, 1.0); });
  EXPECT_FALSE(p.started());
  EXPECT_EQ(p.commanded(), 0.0);
  EXPECT_FALSE(p.stalled());
  EXPECT_EQ(p.ratio(), 0.0);
}

TEST(PathProgress, AGivenPathIsMeasuredAlongItsOwnBends) {
  // An L: 4 m along x, 3 m along y. The body walks it at 0.5 m/s, asked
  // sideways in its own frame (the twist's frame no longer matters), then
  // stops at (4, 1.5) still asked: progress 5.5 m, then a stall.
  PathProgress p(2.0);
  p.followGiven({{0.0, 0.0}, {4.0, 0.0}, {4.0, 3.0}});
  double t = 0.0;
  const auto along = [](double s) {
    const double d = 0.5 * s;
    return d <= 4.0 ? Eigen::Vector2d(d, 0.0) : Eigen::Vector2d(4.0, d - 4.0);
  };
  walk(p, t, 11.0, {0.0, 0.5, 0.0}, along);
  EXPECT_NEAR(p.progress(), 5.5, 1e-3);
  EXPECT_NEAR(p.commanded(), 5.5, 1e-3);
  EXPECT_NEAR((p.reference() - Eigen::Vector2d(4.0, 1.5)).norm(), 0.0, PathProgress::kSpacing);
  EXPECT_FALSE(p.stalled());
  walk(p, t, 2.5, {0.0, 0.5, 0.0}, [](double) { return Eigen::Vector2d(4.0, 1.5); });
  EXPECT_TRUE(p.stalled());
  // What is asked stops at the path's end.
  PathProgress q(100.0);
  q.followGiven({{0.0, 0.0}, {1.0, 0.0}});
  double u = 0.0;
  walk(q, u, 10.0, {0.5, 0.0, 0.0}, [](double s) { return Eigen::Vector2d(std::min(1.0, 0.5 * s), 0.0); });
  EXPECT_NEAR(q.commanded(), 1.0, 1e-9);
  EXPECT_NEAR(q.ratio(), 1.0, 1e-3);
}

}  // namespace
}  // namespace leggo::experiment
