// The leg-health monitor on synthetic signals with a known fault time. The
// healthy drive is modelled independently of the monitor's own expectation
// (a second-order force loop at 25 Hz, ζ 0.7, integrated in fine sub-steps,
// behind two ticks of latency, with 0.2 N·m of sensor noise) and driven by a
// gait-like torque profile: a stance's load stepping in and out each second.
// Each fault must be found after it and within its bound, by the detector
// meant for it, on the right joint; the healthy signals must raise nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "bruce.hpp"
#include "config_fixtures.hpp"
#include "leggo/control/leg_health.hpp"
#include "leggo/diagnostics/alloc_counter.hpp"

namespace leggo::control {
namespace {

constexpr double kDt = 1.0 / 800.0;
constexpr int kLeg = 2;    // RL
constexpr int kJoint = 1;  // femur
constexpr int kWatched = 3 * kLeg + kJoint;

// A drive's force loop as a second-order system: τ̈ = ω²(u − τ) − 2ζωτ̇.
struct Drive {
  double tau = 0.0, rate = 0.0;
  double step(double u, double dt) {
    const double w = 2.0 * std::numbers::pi * 25.0, zeta = 0.7;
    const int n = 20;
    for (int i = 0; i < n; ++i) {
      rate += dt / n * (w * w * (u - tau) - 2.0 * zeta * w * rate);
      tau += dt / n * rate;
    }
    return tau;
  }
};

// Stance-like torques: each joint carries a load in half of every second
// (phase-shifted by leg), with a ramp of 20 ms in and out, plus a swing wiggle.
double commandAt(int j, double t) {
  const double phase = std::fmod(t + 0.5 * (j / 3 % 2), 1.0);
  const double load = (j % 3 == 1 ? -70.0 : j % 3 == 0 ? 8.0 : 12.0);
  const double ramp = std::clamp(std::min(phase, 0.5 - phase) / 0.02, 0.0, 1.0);
  const double wiggle = 2.0 * std::sin(2.0 * std::numbers::pi * 3.0 * t + j);
  return (phase < 0.5 ? load * ramp : 0.0) + wiggle;
}

// Joint angles: mid-range plus a 1 Hz swing of 0.3 rad; the foot asks for it.
double angleAt(const model::RobotModel& robot, int j, double t, double& rate) {
  const auto& spec = robot.legs[static_cast<std::size_t>(j / 3)].joints[static_cast<std::size_t>(j % 3)];
  const double w = 2.0 * std::numbers::pi;
  rate = 0.3 * w * std::cos(w * t + j);
  return 0.5 * (spec.min + spec.max) + 0.3 * std::sin(w * t + j);
}

enum class Inject {
  None, Limp, Short, Bias, NoiseBurst, Spike, OutOfRange, Frozen, FrozenAtRest, ImuLost, Saturated, NearLimit
};

// Saturated: for kSaturatedFor from the fault time the watched femur is
// commanded past its drive's limit (1.5 times it), then for kSwingFor just
// within it (0.95), and all that time its drive gives 15 % less than the
// limit: the force loop open, the rotor's momentum unloading the spring,
// which it has not given back the moment the command comes within the
// limit (as on the two-mass plant). NearLimit: the same drive with the
// command at 0.95 of the limit throughout — a drive short of what it can
// give, which is a fault.
constexpr double kSaturatedFor = 0.2;  // s
constexpr double kSwingFor = 0.08;     // s

struct Outcome {
  LegHealthData health;
  double imu_lost_at = -1.0;
  std::size_t allocations = 0;
};

Outcome simulate(Inject inject, double fault_at, double seconds,
                 const LegHealthParams& params = test::controllerConfig().health) {
  const auto& robot = test::bruce();
  const LegHealthModel model(robot, params, kDt);
  // The watched drive's limit: the rated peak force through its linkage.
  const model::ActuatorLinkage linkage = model::ActuatorLinkage::of(robot, kLeg, kJoint);
  Outcome out;
  std::array<Drive, plant::kNumJoints> drives{};
  std::array<std::array<double, 3>, plant::kNumJoints> pipe{};  // two ticks of latency to each drive
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, 0.2);
  plant::PlantState state;
  plant::JointVector sent = plant::JointVector::Zero(), asked = plant::JointVector::Zero();
  double held = 0.0;
  const int ticks = static_cast<int>(seconds / kDt);
  const diagnostics::AllocationCounter counter;
  for (int k = 0; k < ticks; ++k) {
    const double t = k * kDt;
    const bool faulty = inject != Inject::None && t >= fault_at;
    state.time = t;
    for (int j = 0; j < plant::kNumJoints; ++j) {
      auto& p = pipe[static_cast<std::size_t>(j)];
      // The drive acts on the command sent two ticks ago.
      p[2] = p[1];
      p[1] = p[0];
      p[0] = sent[j];
      double rate = 0.0;
      double q = angleAt(robot, j, t, rate);
      // A drive caps its command at its limit.
      const double limit = j == kWatched ? robot.actuator.peak_force * linkage.momentArm(q) : 1e9;
      double measured = drives[static_cast<std::size_t>(j)].step(std::clamp(p[2], -limit, limit), kDt) + noise(rng);
      const bool short_of_limit = (inject == Inject::Saturated || inject == Inject::NearLimit) && faulty &&
                                  t < fault_at + kSaturatedFor + kSwingFor;
      if (j == kWatched && faulty) {
        switch (inject) {
          case Inject::Limp: measured = noise(rng); break;
          case Inject::Short: measured *= 0.85; break;  // 15 % short of whatever it is asked
          case Inject::Bias: measured += 15.0; break;
          case Inject::NoiseBurst: q += 0.05 * noise(rng) / 0.2; break;
          case Inject::Spike:
            if (k == static_cast<int>(fault_at / kDt)) q += 0.2;  // one glitch only
            break;
          case Inject::OutOfRange: q = robot.legs[kLeg].joints[kJoint].max + 0.3; break;
          case Inject::Frozen:
            if (held == 0.0) held = q;
            q = held;
            break;
          case Inject::FrozenAtRest:
            if (held == 0.0) held = q;
            q = held;
            rate = 0.0;  // nothing asks it to move
            break;
          case Inject::Saturated:
          case Inject::NearLimit:
            if (short_of_limit) measured = -0.85 * limit + noise(rng);
            break;
          default: break;
        }
      }
      state.tau[j] = measured;
      state.q[j] = q;
      asked[j] = rate;
    }
    if (!(inject == Inject::ImuLost && faulty) && k % 8 == 0) state.imu.stamp = t;
    updateLegHealth(model, out.health, state, sent, asked);
    if (!out.health.imu_ok && out.imu_lost_at < 0.0) out.imu_lost_at = t;
    for (int j = 0; j < plant::kNumJoints; ++j) sent[j] = commandAt(j, t);
    const double peak = robot.actuator.peak_force * linkage.momentArm(state.q[kWatched]);
    if (inject == Inject::Saturated && t >= fault_at && t < fault_at + kSaturatedFor) {
      sent[kWatched] = -1.5 * peak;
    } else if ((inject == Inject::Saturated || inject == Inject::NearLimit) && t >= fault_at &&
               t < fault_at + kSaturatedFor + kSwingFor) {
      sent[kWatched] = -0.95 * peak;
    }
  }
  out.allocations = counter.count();
  return out;
}

const LegHealth& watched(const Outcome& o) { return o.health.legs[kLeg]; }

bool byTorque(LegFault f) { return f == LegFault::TorqueTracking || f == LegFault::TorqueSteady; }

void expectOnlyWatchedLegFailed(const Outcome& o) {
  for (int leg = 0; leg < model::kNumLegs; ++leg) {
    if (leg != kLeg) {
      EXPECT_FALSE(o.health.legs[static_cast<std::size_t>(leg)].failed) << "leg " << leg;
    }
  }
  EXPECT_EQ(o.health.failed_legs, 1);
}

TEST(LegHealth, HealthySignalsRaiseNothingInAMinute) {
  const Outcome o = simulate(Inject::None, 0.0, 60.0);
  for (int leg = 0; leg < model::kNumLegs; ++leg) {
    const LegHealth& h = o.health.legs[static_cast<std::size_t>(leg)];
    EXPECT_FALSE(h.failed) << "leg " << leg << " failed at " << h.since << " s: " << toString(h.reason) << " joint "
                           << h.joint;
  }
  EXPECT_TRUE(o.health.imu_ok);
  EXPECT_EQ(o.allocations, 0u);
}

TEST(LegHealth, ALimpActuatorIsFoundByItsTorqueResidualWithinItsPersistence) {
  const double at = 10.1;  // early in a stance of the watched joint: the load stepping in
  const Outcome o = simulate(Inject::Limp, at, 12.0);
  const LegHealth& h = watched(o);
  ASSERT_TRUE(h.failed);
  EXPECT_TRUE(byTorque(h.reason)) << toString(h.reason);
  EXPECT_EQ(h.joint, kJoint);
  EXPECT_GE(h.since, at);
  EXPECT_LE(h.since, at + test::controllerConfig().health.torque_persist + 0.05);
  expectOnlyWatchedLegFailed(o);
}

TEST(LegHealth, ADriveShortByFifteenPercentOfASteadyLoadIsFoundByTheSteadyCheck) {
  // 10.5 N·m short of a 70 N·m stance load: inside the transient allowance
  // (5 N·m + 30 % = 26 N·m) for good, outside the steady one (2 + 5 %).
  const auto& p = test::controllerConfig().health;
  ASSERT_LT(0.15 * 70.0, p.torque_residual + p.torque_residual_share * 0.85 * 70.0);
  const double at = 10.1;  // mid-stance of the watched joint: its load is steady
  const Outcome o = simulate(Inject::Short, at, 12.0);
  const LegHealth& h = watched(o);
  ASSERT_TRUE(h.failed);
  EXPECT_EQ(h.reason, LegFault::TorqueSteady);
  EXPECT_EQ(h.joint, kJoint);
  EXPECT_GE(h.since, at);
  EXPECT_LE(h.since, at + p.steady_persist + 0.02);
  expectOnlyWatchedLegFailed(o);
}

TEST(LegHealth, ADriveShortOfItsLimitWhileCommandedPastItIsNotAFault) {
  // Mid-stance, steady: 15 % short of the limit is outside the steady
  // allowance (2 N·m + 5 %) for 0.28 s, over five times steady_persist.
  const auto& p = test::controllerConfig().health;
  ASSERT_GT(kSwingFor, p.steady_persist);
  ASSERT_GE(p.saturation_hold, kSwingFor);
  const double at = 10.1;
  const Outcome o = simulate(Inject::Saturated, at, 12.0);
  for (int leg = 0; leg < model::kNumLegs; ++leg) {
    const LegHealth& h = o.health.legs[static_cast<std::size_t>(leg)];
    EXPECT_FALSE(h.failed) << "leg " << leg << " failed at " << h.since << " s: " << toString(h.reason);
  }
  // Resting only while the command is past the limit: the spring's swing
  // after it fails the femur.
  LegHealthParams no_hold = p;
  no_hold.saturation_hold = 0.0;
  const Outcome without = simulate(Inject::Saturated, at, 12.0, no_hold);
  const LegHealth& h = watched(without);
  ASSERT_TRUE(h.failed);
  EXPECT_EQ(h.reason, LegFault::TorqueSteady);
  EXPECT_GE(h.since, at + kSaturatedFor);
}

TEST(LegHealth, ADriveShortOfItsLimitWhileCommandedWithinItIsFound) {
  const auto& p = test::controllerConfig().health;
  const double at = 10.1;
  const Outcome o = simulate(Inject::NearLimit, at, 12.0);
  const LegHealth& h = watched(o);
  ASSERT_TRUE(h.failed);
  EXPECT_EQ(h.reason, LegFault::TorqueSteady);
  EXPECT_EQ(h.joint, kJoint);
  EXPECT_GE(h.since, at);
  // The command steps at the fault: a window and the loop's lag pass before
  // the torques are steady again.
  EXPECT_LE(h.since, at + p.steady_window + 0.02 + p.steady_persist);
  expectOnlyWatchedLegFailed(o);
}

TEST(LegHealth, ABiasedTorqueSensorIsFoundByItsResidual) {
  const Outcome o = simulate(Inject::Bias, 10.7, 12.0);  // in swing: small torques, the bias stands out
  const LegHealth& h = watched(o);
  ASSERT_TRUE(h.failed);
  EXPECT_TRUE(byTorque(h.reason)) << toString(h.reason);
  EXPECT_GE(h.since, 10.7);
  EXPECT_LE(h.since, 10.7 + 0.15);
}

TEST(LegHealth, ANoiseBurstIsFoundInAFewTicksAndASingleGlitchIsNot) {
  const Outcome burst = simulate(Inject::NoiseBurst, 10.0, 11.0);
  ASSERT_TRUE(watched(burst).failed);
  EXPECT_EQ(watched(burst).reason, LegFault::EncoderRate);
  EXPECT_LE(watched(burst).since, 10.0 + 0.02);
  const Outcome spike = simulate(Inject::Spike, 10.0, 11.0);
  EXPECT_FALSE(watched(spike).failed) << toString(watched(spike).reason);
}

TEST(LegHealth, AReadingOutsideTheJointRangeIsFoundAtOnce) {
  const Outcome o = simulate(Inject::OutOfRange, 10.0, 10.5);
  ASSERT_TRUE(watched(o).failed);
  EXPECT_EQ(watched(o).reason, LegFault::EncoderRange);
  EXPECT_NEAR(watched(o).since, 10.0, 2 * kDt);
}

TEST(LegHealth, AFrozenReadingIsFoundOnceTheFootHasAskedForTheTravel) {
  const Outcome o = simulate(Inject::Frozen, 10.0, 11.0);
  ASSERT_TRUE(watched(o).failed);
  EXPECT_EQ(watched(o).reason, LegFault::ReadingStuck);
  // When the asked travel, |0.3·2π·cos(2πt + j)| integrated from 10 s, first exceeds frozen_travel.
  const double travel = test::controllerConfig().health.frozen_travel;
  double asked = 0.0, expected = -1.0;
  for (double t = 10.0; t < 11.0 && expected < 0.0; t += 1e-5) {
    asked += std::abs(0.3 * 2.0 * std::numbers::pi * std::cos(2.0 * std::numbers::pi * t + kWatched)) * 1e-5;
    if (asked > travel) expected = t;
  }
  ASSERT_GT(expected, 10.0);
  EXPECT_NEAR(watched(o).since, expected, 3 * kDt);
  // A still reading that nothing asks to move is no fault.
  const Outcome rest = simulate(Inject::FrozenAtRest, 10.0, 11.0);
  EXPECT_FALSE(watched(rest).failed);
}

TEST(LegHealth, AnImuThatStopsIsDeclaredLostAfterItsTimeout) {
  const Outcome o = simulate(Inject::ImuLost, 10.0, 10.5);
  ASSERT_GE(o.imu_lost_at, 10.0);
  EXPECT_LE(o.imu_lost_at, 10.0 + test::controllerConfig().health.imu_timeout + 0.011);
  EXPECT_FALSE(o.health.imu_ok);
}

}  // namespace
}  // namespace leggo::control
