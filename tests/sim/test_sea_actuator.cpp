// The series elastic actuator model: each limit and the force-loop bandwidth
// measured from its behaviour.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "bruce.hpp"
#include "leggo/model/joint_speed_envelope.hpp"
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

// One envelope: the drive's speed limit, where its available torque reaches
// zero, and the core model's envelope (which the limiter's capability and
// `leggo model` read) agree at 20 angles across every joint of every leg.
TEST(SeaActuator, DriveAndEnvelopeAgreeAtTwentyAngles) {
  const auto& robot = test::bruce();
  const model::JointSpeedEnvelope envelope(robot);
  for (int leg = 0; leg < model::kNumLegs; ++leg) {
    for (int k = 0; k < 3; ++k) {
      const auto& joint = robot.legs[static_cast<std::size_t>(leg)].joints[static_cast<std::size_t>(k)];
      const SeaActuator sea(seaParams(robot, k));
      double lowest = 1e9, highest = 0.0;
      for (int n = 0; n < 20; ++n) {
        const double q = joint.min + (joint.max - joint.min) * n / 19.0;
        const double top = envelope.maxSpeed(leg, k, q);
        EXPECT_NEAR(sea.maxSpeed(q), top, 1e-12 * top);
        // The drive gives nothing at the envelope and half its peak at half of it.
        EXPECT_NEAR(sea.availableTorque(q, top, 1.0), 0.0, 1e-9);
        EXPECT_NEAR(sea.availableTorque(q, 0.5 * top, 1.0), 0.5 * sea.peakTorque(q), 1e-9);
        EXPECT_GT(sea.availableTorque(q, 0.99 * top, 1.0), 0.0);
        lowest = std::min(lowest, top);
        highest = std::max(highest, top);
      }
      EXPECT_NEAR(envelope.slowest(leg, k), robot.actuator.max_linear_speed * robot.actuator.peak_force / joint.peak_torque,
                  1e-9);
      EXPECT_LE(envelope.slowest(leg, k), lowest + 1e-12);
      EXPECT_NEAR(envelope.fastest(leg, k), highest, 1e-12 * highest);
    }
  }
}

// Why the envelope departs from Table III (docs/guide/models-and-gaits.md,
// "Joint speeds"): one actuator on a lever makes peak torque × slowest top
// speed = F·v (3200 N × 0.277 m/s, about 886 W) on every joint. The table's
// femur, 112 N·m at 11 rad/s, is far past that; the table's speeds swapped
// between the femur and the coxa/tibia come within 2 % of it.
TEST(SeaActuator, TableIIISpeedsReadSwappedAgainstTheActuatorsPower) {
  const auto& robot = test::bruce();
  const double power = robot.actuator.peak_force * robot.actuator.max_linear_speed;
  EXPECT_NEAR(power, 886.4, 0.05);
  const auto& joints = robot.legs[0].joints;
  const model::JointSpeedEnvelope envelope(robot);
  for (int k = 0; k < 3; ++k) {
    const auto& j = joints[static_cast<std::size_t>(k)];
    EXPECT_NEAR(j.peak_torque * envelope.slowest(0, k), power, 1e-9 * power);  // the envelope: exactly F·v
    const double swapped = joints[static_cast<std::size_t>(k == 1 ? 0 : 1)].paper_max_speed;
    EXPECT_NEAR(j.peak_torque * swapped, power, 0.02 * power) << "joint " << k;
  }
  EXPECT_GT(joints[1].peak_torque * joints[1].paper_max_speed, 1.3 * power);  // the femur as printed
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

// The electrical power drawn: a held torque costs only its current's copper
// loss (F/K_f)² R, with F the actuator force (torque over the arm); a joint
// turning the way its torque pushes adds the mechanical power τ q̇; one
// turned against its torque regenerates nothing. First-order actuator (the
// ideal plant): its motor force is the actuator force.
TEST(SeaActuator, ElectricalPowerIsTheMotorsWorkPlusItsCopperLoss) {
  const auto& robot = test::bruce();
  const auto& joint = robot.legs[0].joints[1];
  const double q = 0.5 * (joint.min + joint.max), tau = 40.0, dt = 1.0 / 800;
  for (double qd : {0.0, 2.0, -2.0}) {
    SCOPED_TRACE(qd);
    SeaActuator sea(seaParams(robot, 1));
    sea.reset(q);
    for (int n = 0; n < 800; ++n) sea.step(tau, q, qd, dt);  // the 30 Hz loop has settled
    const double force = sea.applied() / sea.momentArm(q);
    const double copper = std::pow(force / robot.actuator.force_constant, 2) * robot.actuator.winding_resistance;
    EXPECT_NEAR(sea.applied(), tau, 1e-6);
    EXPECT_NEAR(sea.electricalPower(), copper + std::max(0.0, tau * qd), 1e-6);
  }
  EXPECT_GT(robot.actuator.force_constant, 0.0);
  EXPECT_GT(robot.actuator.winding_resistance, 0.0);
}

}  // namespace
}  // namespace leggo::sim
