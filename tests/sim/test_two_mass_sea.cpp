// The two-mass SEA held against closed-form mechanics: the bare nut–spring
// oscillates at sqrt(k/m); the closed force loop's step response is the
// second-order one its gains were designed for; the joint feels spring force
// × arm; the motor's speed envelope and peak force bind.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "bruce.hpp"
#include "leggo/sim/plant_loader.hpp"
#include "leggo/sim/simulator.hpp"
#include "leggo/sim/two_mass_sea.hpp"

namespace leggo::sim {
namespace {

constexpr double kPi = std::numbers::pi;

// The test's own actuator (values of the realistic profile's order, stated
// here so that the test does not depend on the file), limits from Bruce.
TwoMassSeaParams frictionless() {
  TwoMassSeaParams p;
  p.spring_stiffness = 350e3;
  p.reflected_mass = 300.0;
  p.spring_damping = 0.0;
  p.coulomb_friction = p.viscous_friction = 0.0;
  p.loop_frequency = 25.0;
  p.loop_damping = 0.7;
  p.drive_rate = 64000.0;  // fine steps: the test measures the model, not the integrator
  p.peak_force = test::bruce().actuator.peak_force;
  p.max_linear_speed = test::bruce().actuator.max_linear_speed;
  return p;
}

TEST(TwoMassSea, WithTheLoopAtTheBareResonanceTheNutOscillatesAtSqrtKOverM) {
  TwoMassSeaParams p = frictionless();
  // Kp = 0 and Kd = 0: the motor passes the (zero) target through, so the
  // nut swings freely on the spring against the held output.
  p.loop_frequency = std::sqrt(p.spring_stiffness / p.reflected_mass) / (2.0 * kPi);
  p.loop_damping = 0.0;
  TwoMassSea sea(p);
  ASSERT_NEAR(sea.kp(), 0.0, 1e-12);
  sea.reset(0.100);  // relaxed at 100 mm, then the output moves 1 mm
  const double dt = 1.0 / 16000;
  std::vector<double> crossings;
  double last = 0.0, t = 0.0;
  for (int n = 0; n < 16000; ++n) {
    const double f = sea.step(0.0, 0.101, 0.0, dt);
    t += dt;
    if (n > 0 && (last < 0.0) != (f < 0.0)) crossings.push_back(t);
    last = f;
  }
  ASSERT_GE(crossings.size(), 6u);
  const double period = 2.0 * (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
  EXPECT_NEAR(period, 2.0 * kPi * std::sqrt(p.reflected_mass / p.spring_stiffness), 1e-3);
  // Undamped: the amplitude stays k × 1 mm.
  EXPECT_LT(std::abs(sea.springForce()), 350.0 * 1.0 + 1.0);
}

TEST(TwoMassSea, ClosedForceLoopStepIsTheDesignedSecondOrderResponse) {
  TwoMassSeaParams p = frictionless();
  p.loop_frequency = 25.0;
  p.loop_damping = 0.7;
  TwoMassSea sea(p);
  sea.reset(0.1);
  const double w = 2.0 * kPi * p.loop_frequency, z = p.loop_damping, wd = w * std::sqrt(1.0 - z * z);
  // Small enough that the motor (which starts at (1 + Kp) × target) stays
  // below its peak: the linear response, as designed.
  const double target = 100.0, dt = 1.0 / 8000;
  double t = 0.0, worst = 0.0;
  for (int n = 0; n < 800; ++n) {  // 0.1 s, 2.5 periods
    const double f = sea.step(target, 0.1, 0.0, dt);
    t += dt;
    // m/k F'' + Kd F' + (1 + Kp) F = (1 + Kp) F_d from rest.
    const double expect = target * (1.0 - std::exp(-z * w * t) * (std::cos(wd * t) + z / std::sqrt(1 - z * z) * std::sin(wd * t)));
    worst = std::max(worst, std::abs(f - expect));
  }
  EXPECT_LT(worst, 0.01 * target);
  EXPECT_NEAR(sea.springForce(), target, 1e-3 * target);
  EXPECT_NEAR(sea.deflection(), target / p.spring_stiffness, 1e-6);
}

TEST(TwoMassSea, TheMotorsPeakForceAndSpeedEnvelopeBind) {
  TwoMassSeaParams p = frictionless();
  TwoMassSea sea(p);
  sea.reset(0.1);
  // A huge target: the motor saturates at its peak (one drive step, the nut still at rest).
  const double h = 1.0 / p.drive_rate;
  sea.step(1e6, 0.1, 0.0, h);
  EXPECT_NEAR(sea.motorForce(), p.peak_force, 1e-9);
  // The motor pushing the way the nut runs: its force falls linearly to zero
  // at the top speed (the spring can still drag the nut faster).
  sea.reset(0.1);
  double length = 0.1;
  bool fast = false;
  for (int n = 0; n < 64000 / 4; ++n) {  // 0.25 s
    const double v = sea.nutVelocity();
    length += 0.5 * h;  // the output runs away at 0.5 m/s, far beyond 0.277 m/s
    sea.step(1e6, length, 0.5, h);
    const double envelope = p.peak_force * std::max(0.0, 1.0 - std::abs(v) / p.max_linear_speed);
    EXPECT_LE(sea.motorForce(), envelope + 1e-9) << n;
    fast |= v > 0.9 * p.max_linear_speed;
  }
  EXPECT_TRUE(fast);  // the envelope's falling part was reached
}

TEST(TwoMassSea, TheJointFeelsSpringForceTimesArmAndTheSensorReadsIt) {
  const auto& robot = test::bruce();
  SeaParams p = seaParams(robot, 1);
  p.model = ActuatorModel::TwoMass;
  p.two_mass = loadPlantProfile(test::sourcePath("config/plants/realistic.yaml")).two_mass;
  SeaActuator sea(p);
  const double q = -0.25;
  sea.reset(q);
  double applied = 0.0;
  for (int n = 0; n < 1600; ++n) applied = sea.step(20.0, q, 0.0, 1.0 / 1600);  // 1 s towards 20 N·m
  EXPECT_NEAR(applied, sea.springForce() * sea.momentArm(q), 1e-9);
  EXPECT_NEAR(applied, 20.0, 0.05);  // the force loop settles (Coulomb friction leaves a trace)
  // At rest the spring's damping carries nothing: the force is k × deflection.
  EXPECT_NEAR(sea.deflection() * p.two_mass.spring_stiffness, sea.springForce(), 0.5);
}

// The motor's work and current, against closed forms: once the nut moves
// with an output that moves at a constant rate, the motor's force is the
// spring's plus the nut's friction, so its power is (F + F_c + b v) v while
// it pushes the way the nut goes and nothing (none regenerated) when it is
// pushed back; ∫Fₘ² dt per second is that force squared.
TEST(TwoMassSea, TheMotorsWorkAndCurrentAreThoseOfTheForceItHoldsAtTheSpeedItMoves) {
  TwoMassSeaParams p = frictionless();
  p.coulomb_friction = 30.0;
  p.viscous_friction = 200.0;
  const double force = 500.0, dt = 1.0 / 800;
  for (double rate : {0.05, -0.05, 0.0}) {
    SCOPED_TRACE(rate);
    TwoMassSea sea(p);
    sea.reset(0.1);
    double length = 0.1;
    for (int n = 0; n < 1600; ++n) {  // 2 s: the loop has long settled
      sea.step(force, length, rate, dt);
      length += rate * dt;
    }
    const double friction = p.coulomb_friction * std::tanh(rate / 1e-3) + p.viscous_friction * rate;
    const double motor = force + friction;
    EXPECT_NEAR(sea.positiveWork() / dt, std::max(0.0, motor * rate), 0.01 * std::abs(motor * rate) + 1e-6);
    EXPECT_NEAR(sea.forceSquaredIntegral() / dt, motor * motor, 0.01 * motor * motor);
  }
}

}  // namespace
}  // namespace leggo::sim
