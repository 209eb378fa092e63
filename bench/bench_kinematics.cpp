// Per-leg kinematics costs, the building blocks of the 800 Hz tick.
// Run: build/bench/bench_kinematics
#include <benchmark/benchmark.h>

#include "leggo/config/robot_loader.hpp"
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

void CapabilityAnalysis(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(leggo::model::analyseCapability(bruce()));
}
BENCHMARK(CapabilityAnalysis)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
