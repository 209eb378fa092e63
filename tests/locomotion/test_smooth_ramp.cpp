// The jerk-bounded twist ramp, measured from outside: finite differences of
// its value give its rate, whose finite differences give the jerk; both
// limits hold (rate in norm, jerk ≤ 2J while the old rate brakes, J after),
// the goal is reached exactly, a retarget keeps value and rate continuous,
// predictions match what the ramp later does, and the S-curve's integral
// matches a trapezoid sum.
#include <gtest/gtest.h>

#include <random>

#include "leggo/locomotion/smooth_ramp.hpp"

namespace leggo::locomotion {
namespace {

constexpr double kA = 1.0, kJ = 10.0;

TEST(SmoothRamp, LimitsHoldAndTheGoalIsReachedThroughRandomRetargets) {
  SmoothRamp<2> ramp(kA, kJ);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> goal(-1.0, 1.0), when(0.02, 0.6);
  const double dt = 1e-4;
  Eigen::Vector2d v_prev = ramp.value(), a_prev = Eigen::Vector2d::Zero();
  double next_change = 0.0, worst_rate = 0.0, worst_jerk = 0.0, worst_rate_error = 0.0;
  for (int k = 0; k < 100000; ++k) {
    const double t = k * dt;
    if (t >= next_change) {
      ramp.setGoal(Eigen::Vector2d(goal(rng), goal(rng)));
      next_change = t + when(rng);
    }
    ramp.advance(dt);
    const Eigen::Vector2d v = ramp.value();
    const Eigen::Vector2d a_fd = (v - v_prev) / dt;  // rate over the step, from values only
    worst_rate = std::max(worst_rate, a_fd.norm());
    if (k > 0) worst_jerk = std::max(worst_jerk, (a_fd - a_prev).norm() / dt);
    // The reported rate is the derivative of the value (to O(dt·J)).
    worst_rate_error = std::max(worst_rate_error, (ramp.rate() - a_fd).norm());
    v_prev = v;
    a_prev = a_fd;
  }
  EXPECT_LE(worst_rate, kA * (1.0 + 1e-9));
  EXPECT_LE(worst_jerk, 2.0 * kJ * 1.01);
  EXPECT_LT(worst_rate_error, kJ * dt);
  // Left alone, it settles exactly on the goal with zero rate.
  const Eigen::Vector2d target(0.3, -0.2);
  ramp.setGoal(target);
  ramp.advance(10.0);
  EXPECT_TRUE(ramp.settled());
  EXPECT_EQ(ramp.value(), target);
  EXPECT_EQ(ramp.rate(), Eigen::Vector2d::Zero());
}

TEST(SmoothRamp, AStepTakesTheTimeOptimalSCurve) {
  // From rest to 0.5 with A = 1, J = 10: 0.1 s of jerk, 0.4 s at A, 0.1 s
  // of jerk: 0.6 s in all (a linear ramp would take 0.5 s).
  SmoothRamp<1> ramp(kA, kJ);
  ramp.setGoal(Eigen::Matrix<double, 1, 1>(0.5));
  EXPECT_NEAR(ramp.duration(), 0.6, 1e-12);
  Eigen::Matrix<double, 1, 1> v, a;
  ramp.predict(0.05, v, a);
  EXPECT_NEAR(a(0), kJ * 0.05, 1e-12);
  EXPECT_NEAR(v(0), 0.5 * kJ * 0.05 * 0.05, 1e-12);
  ramp.predict(0.3, v, a);
  EXPECT_NEAR(a(0), kA, 1e-12);
  EXPECT_NEAR(v(0), 0.5 * kA * 0.1 + kA * 0.2, 1e-12);
}

TEST(SmoothRamp, PredictionsAreWhatTheRampLaterDoes) {
  SmoothRamp<2> ramp(kA, kJ);
  ramp.setGoal(Eigen::Vector2d(0.4, 0.1));
  ramp.advance(0.13);
  ramp.setGoal(Eigen::Vector2d(-0.2, 0.3));  // mid-ramp, with a non-zero rate
  Eigen::Vector2d v, a;
  ramp.predict(0.37, v, a);
  const SmoothRamp<2> later = ramp.replanned(0.2, Eigen::Vector2d(0.1, 0.1));
  for (int k = 0; k < 37; ++k) ramp.advance(0.01);
  EXPECT_LT((ramp.value() - v).norm(), 1e-12);
  EXPECT_LT((ramp.rate() - a).norm(), 1e-12);
  // A plan made ahead starts from the predicted state.
  SmoothRamp<2> copy(kA, kJ);
  copy = later;
  Eigen::Vector2d v0, a0;
  copy.predict(0.0, v0, a0);
  EXPECT_EQ(copy.goal(), Eigen::Vector2d(0.1, 0.1));
  EXPECT_GT(v0.norm(), 0.0);
}

TEST(SmoothRamp, SCurveIntegralMatchesATrapezoidSum) {
  for (double d : {0.05, 0.5, 2.0}) {  // without and with a hold at the peak rate
    const SCurve c(d, kA, kJ);
    const double h = 1e-5;
    double sum = 0.0, prev = 0.0, rate = 0.0;
    for (double t = h; t <= c.duration() + 0.3; t += h) {
      double v = 0.0;
      c.evaluate(t, v, rate);
      sum += 0.5 * (prev + v) * h;
      prev = v;
      const double exact = c.integral(t);
      ASSERT_NEAR(sum, exact, 1e-6 * (1.0 + exact)) << "d " << d << " t " << t;
    }
  }
}

}  // namespace
}  // namespace leggo::locomotion
