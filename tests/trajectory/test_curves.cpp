// Bézier derivatives against finite differences, stance flow against an
// independent numerical integration, and the swing construction's C² joins
// and boundary conditions measured from the evaluated curves.
#include <gtest/gtest.h>

#include <random>

#include "leggo/trajectory/bezier.hpp"
#include "swing_checks.hpp"
#include "leggo/trajectory/stance_motion.hpp"
#include "leggo/trajectory/swing_plan.hpp"

namespace leggo::trajectory {
namespace {

Eigen::Vector3d randomVector(std::mt19937_64& rng, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  return {u(rng), u(rng), u(rng)};
}

TEST(QuarticBezier, DerivativesMatchFiniteDifferences) {
  std::mt19937_64 rng(1);
  constexpr double h = 1e-5;
  for (int n = 0; n < 200; ++n) {
    QuarticBezier c;
    for (auto& p : c.p) p = randomVector(rng, 1.0);
    for (double w : {0.0 + h, 0.1, 0.37, 0.5, 0.81, 1.0 - h}) {
      const Eigen::Vector3d d = (c.position(w + h) - c.position(w - h)) / (2 * h);
      const Eigen::Vector3d dd = (c.position(w + h) - 2 * c.position(w) + c.position(w - h)) / (h * h);
      EXPECT_LT((d - c.derivative(w)).norm(), 1e-8);
      EXPECT_LT((dd - c.secondDerivative(w)).norm(), 1e-4);
    }
    EXPECT_LT((c.position(0) - c.p[0]).norm(), 1e-15);
    EXPECT_LT((c.position(1) - c.p[4]).norm(), 1e-15);
  }
}

// RK4 on ṙ = −(v + ω × r), a different method from the closed form.
Eigen::Vector3d integrateNumerically(const Twist& tw, Eigen::Vector3d r, double t) {
  const int steps = 20000;
  const double h = t / steps;
  for (int k = 0; k < steps; ++k) {
    const auto f = [&](const Eigen::Vector3d& x) { return stanceVelocity(tw, x); };
    const Eigen::Vector3d k1 = f(r), k2 = f(r + 0.5 * h * k1), k3 = f(r + 0.5 * h * k2), k4 = f(r + h * k3);
    r += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return r;
}

TEST(StanceMotion, ClosedFormFlowMatchesNumericalIntegration) {
  const Eigen::Vector3d r0(0.5, 0.5, -0.365);
  for (const Twist& tw : {Twist{0.5, 0, 0}, Twist{0, 0.3, 0}, Twist{0, 0, 0.6}, Twist{0.4, -0.2, 0.5},
                          Twist{0.1, 0.0, 1e-8}}) {
    for (double t : {0.01, 0.25, 0.5, -0.25}) {
      EXPECT_LT((flowStance(tw, r0, t) - integrateNumerically(tw, r0, t)).norm(), 1e-11)
          << tw.vx << " " << tw.vy << " " << tw.wz << " t=" << t;
    }
  }
}

TEST(StanceMotion, FlowIsAGroupInTime) {
  const Twist tw{0.3, 0.1, 0.7};
  const Eigen::Vector3d r0(-0.4, -0.5, -0.3);
  EXPECT_LT((flowStance(tw, flowStance(tw, r0, 0.2), 0.3) - flowStance(tw, r0, 0.5)).norm(), 1e-14);
  EXPECT_LT((flowStance(tw, flowStance(tw, r0, 0.4), -0.4) - r0).norm(), 1e-14);
}

struct Fixture {
  TipState start, end;
  SwingTarget target;
  SwingSplit split{0.25, 0.5, 0.25};
  double rate = 2.0;  // 0.5 s swing
};

Fixture randomFixture(std::mt19937_64& rng) {
  Fixture f;
  const Twist tw{std::uniform_real_distribution<double>(-0.6, 0.6)(rng),
                 std::uniform_real_distribution<double>(-0.3, 0.3)(rng),
                 std::uniform_real_distribution<double>(-0.5, 0.5)(rng)};
  const Eigen::Vector3d nominal(0.0, 0.515, -0.365);
  f.start = stanceState(tw, nominal, 0.25);
  f.end = stanceState(tw, nominal, -0.25);
  f.target.touchdown = f.end;
  f.target.liftoff_point = f.start.position;
  f.target.swing_height = 0.1;
  f.rate = std::uniform_real_distribution<double>(1.0, 4.0)(rng);
  return f;
}

void expectSameState(const TipState& a, const TipState& b, double tol_p, double tol_v, double tol_a) {
  EXPECT_LT((a.position - b.position).norm(), tol_p);
  EXPECT_LT((a.velocity - b.velocity).norm(), tol_v);
  EXPECT_LT((a.acceleration - b.acceleration).norm(), tol_a);
}

using test::expectC2AtJoins;

TEST(SwingPlan, FullSwingIsC2AtBothEndsAndJoinsAndReachesSwingHeight) {
  std::mt19937_64 rng(9);
  for (int n = 0; n < 500; ++n) {
    Fixture f = randomFixture(rng);
    SwingPlan plan;
    plan.plan(f.start, 0.0, f.rate, f.split, f.target);
    ASSERT_EQ(plan.curveCount(), 3);
    expectSameState(plan.evaluate(0.0), f.start, 1e-12, 1e-10, 1e-8);
    expectSameState(plan.evaluate(1.0), f.end, 1e-12, 1e-10, 1e-8);
    expectC2AtJoins(plan);
    // Mid-swing (the middle of the midswing curve) is at swing height.
    const double ground = std::max(f.start.position.z(), f.end.position.z());
    EXPECT_NEAR(plan.evaluate(0.5).position.z(), ground + 0.1, 1e-12);
    // Never below the ground, never much above swing height.
    for (int k = 0; k <= 200; ++k) {
      const double z = plan.evaluate(k / 200.0).position.z();
      EXPECT_GE(z, ground - 1e-12);
      EXPECT_LE(z, ground + 0.1 * 1.25);
    }
  }
}

TEST(SwingPlan, ReplanningKeepsPositionVelocityAccelerationAtTheSwitch) {
  std::mt19937_64 rng(17);
  for (int n = 0; n < 300; ++n) {
    Fixture f = randomFixture(rng);
    SwingPlan plan;
    plan.plan(f.start, 0.0, f.rate, f.split, f.target);
    const double s = std::uniform_real_distribution<double>(0.02, 0.98)(rng);
    const TipState now = plan.evaluate(s);
    // A new target and a new speed of progress, as after a command change.
    SwingTarget moved = f.target;
    moved.touchdown.position += Eigen::Vector3d(0.03, -0.01, 0.0);
    const double new_rate = f.rate * 1.2;
    SwingPlan replanned;
    replanned.plan(now, s, new_rate, f.split, moved);
    const TipState after = replanned.evaluate(s);
    expectSameState(after, now, 1e-12, 1e-9, 1e-6);
    expectC2AtJoins(replanned);
    // It still lands on the (new) foothold with the landing velocity.
    const TipState end = replanned.evaluate(1.0);
    EXPECT_LT((end.position - moved.touchdown.position).norm(), 1e-12);
    EXPECT_LT((end.velocity - moved.touchdown.velocity).norm(), 1e-9);
  }
}

}  // namespace
}  // namespace leggo::trajectory
