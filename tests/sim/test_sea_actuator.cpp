// The series elastic actuator model: each limit and the force-loop bandwidth
// measured from its behaviour.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "bruce.hpp"
#include "leggo/sim/simulator.hpp"

namespace leggo::sim {
namespace {

TEST(SeaActuator, PeakTorqueAtMidRangeIsTheRatingAndFallsTowardsTheLimits) {
  const auto& robot = test::bruce();
  for (int k = 0; k < 3; ++k) {
    const auto& joint = robot.legs[0].joints[static_cast<std::size_t>(k)];
    const SeaActuator sea(seaParams(robot, k));
    const double mid = 0.5 * (joint.min + joint.max);
    EXPECT_NEAR(sea.peakTorque(mid), joint.peak_torque, 1e-9);
    // The continuous rating: 847 N through the same arm (the paper's 21/30/21 N·m, within 1 %).
    EXPECT_NEAR(sea.continuousTorque(mid), joint.continuous_torque, 0.01 * joint.continuous_torque + 0.2);
    // Largest at mid-range, smaller towards both limits.
    for (double q = joint.min; q <= joint.max; q += 0.01) EXPECT_LE(sea.peakTorque(q), joint.peak_torque + 1e-9);
    EXPECT_LT(sea.peakTorque(joint.min), 0.85 * joint.peak_torque);
    EXPECT_LT(sea.peakTorque(joint.max), 0.85 * joint.peak_torque);
    // Joint speed limit = linear speed / arm.
    EXPECT_NEAR(sea.maxSpeed(mid), robot.actuator.max_linear_speed / (joint.peak_torque / robot.actuator.peak_force), 1e-9);
  }
}

TEST(SeaActuator, CommandIsSaturatedAtTheTorqueSpeedEnvelope) {
  const auto& robot = test::bruce();
  SeaActuator sea(seaParams(robot, 1));  // femur
  const double mid = 0.5 * (-1.1 + 0.6);
  const double vmax = sea.maxSpeed(mid);
  EXPECT_NEAR(sea.availableTorque(mid, 0.0, 1.0), 112.0, 1e-9);
  EXPECT_NEAR(sea.availableTorque(mid, 0.5 * vmax, 1.0), 56.0, 1e-9);   // motoring: linear fall
  EXPECT_NEAR(sea.availableTorque(mid, vmax, 1.0), 0.0, 1e-9);          // none at the speed limit
  EXPECT_NEAR(sea.availableTorque(mid, -0.5 * vmax, 1.0), 112.0, 1e-9); // braking: the full force
  // A huge command settles at the peak, not above.
  for (int n = 0; n < 4000; ++n) sea.step(1000.0, mid, 0.0, 1.0 / 1600);
  EXPECT_NEAR(sea.applied(), 112.0, 1e-6);
  EXPECT_GT(sea.saturation(), 800.0);
  sea.reset(mid);
  for (int n = 0; n < 4000; ++n) sea.step(-1000.0, mid, 0.0, 1.0 / 1600);
  EXPECT_NEAR(sea.applied(), -112.0, 1e-6);
}

TEST(SeaActuator, StepResponseHasTheConfiguredBandwidth) {
  const auto& robot = test::bruce();
  SeaActuator sea(seaParams(robot, 0));
  const double dt = 1.0 / 16000;
  const double tau = 1.0 / (2 * std::numbers::pi * robot.actuator.force_bandwidth);  // time constant
  double t = 0.0, at_tau = 0.0;
  while (t < 5 * tau) {
    sea.step(10.0, 0.0, 0.0, dt);
    t += dt;
    if (at_tau == 0.0 && t >= tau) at_tau = sea.applied();
  }
  EXPECT_NEAR(at_tau / 10.0, 1.0 - std::exp(-1.0), 0.01);  // 63 % after one time constant
  EXPECT_NEAR(sea.applied(), 10.0 * (1.0 - std::exp(-5.0)), 0.02);
}

TEST(SeaActuator, ThermalStateReachesOneAtTheContinuousRating) {
  const auto& robot = test::bruce();
  SeaActuator sea(seaParams(robot, 1));
  const double mid = 0.5 * (-1.1 + 0.6);
  const double cont = sea.continuousTorque(mid);
  for (int n = 0; n < 1600 * 600; ++n) sea.step(cont, mid, 0.0, 1.0 / 1600);  // ten time constants
  EXPECT_NEAR(sea.thermalLoad(), 1.0, 1e-3);
  sea.reset(mid);
  for (int n = 0; n < 1600 * 600; ++n) sea.step(2 * cont, mid, 0.0, 1.0 / 1600);
  EXPECT_NEAR(sea.thermalLoad(), 4.0, 4e-3);  // losses go with force squared
}

}  // namespace
}  // namespace leggo::sim
