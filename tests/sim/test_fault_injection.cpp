// Each injected fault against MuJoCo's own state: the sensor faults change
// only what the controller is told (the reading against qpos, the applied
// torque, the IMU's stamp), the actuator faults change what reaches the
// joint (qfrc_applied and the joint's motion), each from its time on and
// not before. Bruce starts in a mid-range posture with the joints
// commanded a steady torque, so that every joint moves.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "bruce.hpp"
#include "leggo/sim/simulator.hpp"
#include "sim_fixtures.hpp"

namespace leggo::sim {
namespace {

constexpr int kJoint = 3 * 2 + 1;  // RL femur
constexpr double kFaultAt = 0.1;   // s

plant::JointVector midRange() {
  plant::JointVector q;
  const auto& robot = test::bruce();
  for (int j = 0; j < plant::kNumJoints; ++j) {
    const auto& s = robot.legs[static_cast<std::size_t>(j / 3)].joints[static_cast<std::size_t>(j % 3)];
    q[j] = 0.5 * (s.min + s.max);
  }
  return q;
}

Fault fault(FaultType type) {
  Fault f;
  f.type = type;
  f.t = kFaultAt;
  f.leg = 2;
  f.joint = 1;
  return f;
}

struct Tick {
  double t;
  plant::PlantState sensed;
  double qpos, qvel, applied, qfrc;
};

// 0.3 s with every joint commanded `torque`, one fault injected.
std::vector<Tick> simulate(const std::string& profile, const Faults& faults, double torque) {
  Simulator sim(test::bruce(), TerrainSpec{}, test::simOptions(profile));
  sim.setFaults(faults);
  sim.reset(midRange());
  plant::JointCommand command;
  command.tau.setConstant(torque);
  std::vector<Tick> out;
  for (int k = 0; k < 240; ++k) {
    Tick tick;
    tick.t = sim.time();
    tick.sensed = sim.sense();
    sim.step(command);
    tick.qpos = sim.data()->qpos[7 + kJoint];
    tick.qvel = sim.data()->qvel[6 + kJoint];
    tick.applied = sim.appliedTorque()[kJoint];
    tick.qfrc = sim.data()->qfrc_applied[6 + kJoint];
    out.push_back(tick);
  }
  return out;
}

TEST(FaultInjection, ATorqueBiasChangesTheReadingOnlyAndOnlyFromItsTime) {
  Fault f = fault(FaultType::TorqueBias);
  f.bias = 7.5;
  const auto ticks = simulate("ideal", {f}, 3.0);  // ideal: no sensing delay, the reading is the applied torque
  const auto clean = simulate("ideal", {}, 3.0);
  for (std::size_t k = 1; k < ticks.size(); ++k) {
    // The torque a tick senses is what the previous step applied.
    const double offset = ticks[k].sensed.tau[kJoint] - ticks[k - 1].applied;
    EXPECT_NEAR(offset, ticks[k].t >= kFaultAt ? 7.5 : 0.0, 1e-9) << ticks[k].t;
    EXPECT_DOUBLE_EQ(ticks[k].qpos, clean[k].qpos);  // the robot moves as without it
  }
}

TEST(FaultInjection, AFrozenEncoderRepeatsItsReadingWhileTheJointMoves) {
  const auto ticks = simulate("ideal", {fault(FaultType::EncoderFrozen)}, 3.0);
  double held = 0.0, moved = 0.0, first = 0.0;
  bool have = false;
  for (const Tick& t : ticks) {
    if (t.t < kFaultAt) continue;
    if (!have) {
      held = t.sensed.q[kJoint];
      first = t.qpos;
      have = true;
    }
    EXPECT_EQ(t.sensed.q[kJoint], held);
    EXPECT_EQ(t.sensed.qd[kJoint], 0.0);
    moved = std::max(moved, std::abs(t.qpos - first));
  }
  EXPECT_GT(moved, 0.01) << "the joint should have moved under the frozen reading";
}

TEST(FaultInjection, EncoderNoiseHasTheStatedSpreadWhileItLasts) {
  Fault f = fault(FaultType::EncoderNoise);
  f.noise = 0.02;
  f.duration = 0.15;
  const auto ticks = simulate("ideal", {f}, 3.0);
  double sum2 = 0.0, after = 0.0;
  int n = 0;
  for (std::size_t k = 1; k < ticks.size(); ++k) {
    const double error = ticks[k].sensed.q[kJoint] - ticks[k - 1].qpos;  // no sensing delay on the ideal plant
    if (f.activeAt(ticks[k].t)) {
      sum2 += error * error;
      ++n;
    } else {
      after = std::max(after, std::abs(error));
    }
  }
  ASSERT_GT(n, 100);
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.02, 0.004);
  EXPECT_LT(after, 1e-3);  // the shipped encoder's quantum, outside the burst
}

TEST(FaultInjection, AnImuDropoutHoldsTheLastSampleForItsDuration) {
  Fault f;
  f.type = FaultType::ImuDropout;
  f.t = kFaultAt;
  f.duration = 0.1;
  const auto ticks = simulate("realistic", {f}, 3.0);
  double last_stamp = -1.0, stamp_in_dropout = -1.0;
  for (const Tick& t : ticks) {
    const double stamp = t.sensed.imu.stamp;
    if (t.t > kFaultAt + 0.003 && t.t < kFaultAt + 0.1) {  // one tick of sensing delay
      if (stamp_in_dropout < 0.0) stamp_in_dropout = stamp;
      EXPECT_EQ(stamp, stamp_in_dropout) << t.t;
    }
    last_stamp = stamp;
  }
  EXPECT_LT(stamp_in_dropout, kFaultAt + 1e-9);
  EXPECT_GT(last_stamp, kFaultAt + 0.1);  // samples came back
}

TEST(FaultInjection, ABrokenLinkageAndALimpDriveDeliverNoTorqueAndReadNone) {
  for (FaultType type : {FaultType::BrokenLinkage, FaultType::Limp}) {
    const auto ticks = simulate("realistic", {fault(type)}, 40.0);
    for (std::size_t k = 0; k < ticks.size(); ++k) {
      const Tick& t = ticks[k];
      if (t.t < kFaultAt + 0.01) continue;
      // MuJoCo is given what the joint feels: nothing, or the back-driven screw's drag.
      EXPECT_EQ(t.qfrc, t.applied);
      if (type == FaultType::BrokenLinkage) {
        EXPECT_EQ(t.applied, 0.0);
      }
      EXPECT_LT(std::abs(t.applied), 0.1 * 40.0) << toString(type) << " at " << t.t;
      EXPECT_NEAR(t.sensed.tau[kJoint], 0.0, 1e-12) << toString(type);
    }
    // Without the fault the same drive gives the joint torque all along.
    const auto clean = simulate("realistic", {}, 40.0);
    double faulted_sum = 0.0, clean_sum = 0.0;
    for (std::size_t k = 0; k < ticks.size(); ++k) {
      if (ticks[k].t < kFaultAt + 0.01) continue;
      faulted_sum += std::abs(ticks[k].applied);
      clean_sum += std::abs(clean[k].applied);
    }
    EXPECT_GT(clean_sum, 5.0 * faulted_sum) << toString(type);
  }
}

TEST(FaultInjection, AWeakActuatorSaturatesAtItsFractionOfThePeakForce) {
  Fault f = fault(FaultType::Weak);
  f.fraction = 0.25;
  const auto& femur = test::bruce().legs[2].joints[1];
  const auto ticks = simulate("realistic", {f}, 0.9 * femur.peak_torque);
  double largest = 0.0;
  for (const Tick& t : ticks) {
    if (t.t > kFaultAt + 0.1) largest = std::max(largest, std::abs(t.applied));
  }
  // The cap is a quarter of the peak force times the arm (at most the rated peak torque).
  EXPECT_LE(largest, 0.25 * femur.peak_torque * 1.05);
  EXPECT_GT(largest, 0.25 * femur.peak_torque * 0.5);
}

// The jammed screw leaves the series spring between the joint and a motor
// that no longer moves: the joint is held elastically, its torque
// −k·r²·(q − q_lock) (less the spring's damping), k the profile's spring
// stiffness and r the linkage's arm, computed here from the geometry
// (r = a·b·sin θ / L, θ = q + φ0, the arm largest at mid-range).
TEST(FaultInjection, ALockedJointIsHeldByItsSpringAgainstTheDrive) {
  const auto ticks = simulate("realistic", {fault(FaultType::Locked)}, 60.0);
  const auto& robot = test::bruce();
  const auto& femur = robot.legs[2].joints[1];
  const double a = robot.actuator.mount_distance, b = femur.peak_torque / robot.actuator.peak_force;
  const double phi0 = std::acos(b / a) - 0.5 * (femur.min + femur.max);
  const double k_spring = test::simOptions("realistic").plant.two_mass.spring_stiffness;
  // applied = k_eff·x + c_eff·v with x = −r²(q − q_lock), v = −r²·q̇, by least squares.
  double locked_at = 0.0, moved = 0.0, sxx = 0.0, sxv = 0.0, svv = 0.0, sxy = 0.0, svy = 0.0;
  for (const Tick& t : ticks) {
    if (t.t < kFaultAt) continue;
    if (locked_at == 0.0) locked_at = t.qpos;
    moved = std::max(moved, std::abs(t.qpos - locked_at));
    const double theta = t.qpos + phi0;
    const double arm = a * b * std::sin(theta) / std::sqrt(a * a + b * b - 2 * a * b * std::cos(theta));
    const double x = -arm * arm * (t.qpos - locked_at), v = -arm * arm * t.qvel;
    sxx += x * x;
    sxv += x * v;
    svv += v * v;
    sxy += x * t.applied;
    svy += v * t.applied;
  }
  ASSERT_GT(moved, 0.01) << "the load should deflect the spring";
  const double det = sxx * svv - sxv * sxv;
  ASSERT_GT(det, 0.0);
  const double k_eff = (sxy * svv - svy * sxv) / det;
  // The stiffness the joint showed, against the profile's (its seed's draw scales it by at most 15 %).
  EXPECT_NEAR(k_eff / k_spring, 1.0, 0.2) << "k_eff " << k_eff << " N/m";
}

}  // namespace
}  // namespace leggo::sim
