// Per-leg kinematics and dynamics costs, the building blocks of the 800 Hz tick.
// Run: build/bench/bench_kinematics
#include <benchmark/benchmark.h>

#include "leggo/config/robot_loader.hpp"
#include "leggo/control/kdl_leg_dynamics.hpp"
#include "leggo/control/leg_dynamics.hpp"
#include "leggo/model/capability.hpp"
#include "leggo/model/leg_kinematics.hpp"

namespace {

const leggo::model::RobotModel& bruce() {
  static const auto robot =
      leggo::config::loadRobot(std::string(LEGGO_SOURCE_DIR) + "/config/robots/bruce.yaml");
  return robot;
}

const leggo::model::JointVector kStance(0.1, 0.05, 1.5);

void ForwardKinematics(benchmark::State& state) {
  const auto& leg = bruce().legs[0];
  for (auto _ : state) benchmark::DoNotOptimize(leggo::model::tipPosition(leg, kStance));
}
BENCHMARK(ForwardKinematics);

void Jacobian(benchmark::State& state) {
  const auto& leg = bruce().legs[0];
  for (auto _ : state) benchmark::DoNotOptimize(leggo::model::tipJacobian(leg, kStance));
}
BENCHMARK(Jacobian);

void InverseKinematicsReachable(benchmark::State& state) {
  const auto& leg = bruce().legs[0];
  const Eigen::Vector3d target = leggo::model::tipPosition(leg, kStance);
  for (auto _ : state) benchmark::DoNotOptimize(leggo::model::inverseKinematics(leg, target));
}
BENCHMARK(InverseKinematicsReachable);

void InverseKinematicsOutsideLimits(benchmark::State& state) {
  const auto& leg = bruce().legs[0];
  const Eigen::Vector3d target = leg.pivot + Eigen::Vector3d(0.45, 0.1, -0.35);
  for (auto _ : state) benchmark::DoNotOptimize(leggo::model::inverseKinematics(leg, target));
}
BENCHMARK(InverseKinematicsOutsideLimits);

void JointVelocities(benchmark::State& state) {
  const auto& leg = bruce().legs[0];
  leggo::model::JointVector qd;
  for (auto _ : state) {
    leggo::model::jointVelocities(leg, kStance, Eigen::Vector3d(-0.5, 0.0, 0.1), qd);
    benchmark::DoNotOptimize(qd);
  }
}
BENCHMARK(JointVelocities);

// The leg's inverse dynamics, twelve calls a tick: the controller's own
// recursion and KDL's generic solver on the same chain.
const leggo::model::JointVector kStanceRate(0.4, -1.2, 2.0), kStanceAccel(5.0, -30.0, 40.0);

template <class Dynamics>
void InverseDynamics(benchmark::State& state) {
  Dynamics dynamics(bruce().legs[0], Eigen::Vector3d(0, 0, -9.81));
  leggo::model::JointVector tau;
  for (auto _ : state) {
    dynamics.torques(kStance, kStanceRate, kStanceAccel, tau);
    benchmark::DoNotOptimize(tau);
  }
}
BENCHMARK(InverseDynamics<leggo::control::LegDynamics>);
BENCHMARK(InverseDynamics<leggo::control::KdlLegDynamics>);

void CapabilityAnalysis(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(leggo::model::analyseCapability(bruce()));
}
BENCHMARK(CapabilityAnalysis)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
