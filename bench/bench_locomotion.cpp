// Cost of one Locomotion Engine tick (all six legs), steady walking, and of a
// command change (which recomputes the IK-checked limit).
// Run: build/bench/bench_locomotion
#include <benchmark/benchmark.h>

#include "leggo/config/controller_loader.hpp"
#include "leggo/config/gait_loader.hpp"
#include "leggo/config/robot_loader.hpp"
#include "leggo/locomotion/locomotion_engine.hpp"

namespace {

struct Setup {
  leggo::model::RobotModel robot;
  leggo::gait::GaitTable gaits;
  leggo::config::ControllerConfig controller;
  Setup() {
    const std::string root = LEGGO_SOURCE_DIR;
    robot = leggo::config::loadRobot(root + "/config/robots/bruce.yaml");
    gaits = leggo::config::loadGaits(root + "/config/gaits.yaml");
    controller = leggo::config::loadController(root + "/config/controller.yaml");
  }
};

const Setup& setup() {
  static const Setup s;
  return s;
}

void SteadyTick(benchmark::State& state, const char* gait) {
  leggo::locomotion::LocomotionEngine engine(setup().robot, setup().controller.locomotion, setup().gaits, gait);
  engine.setTwist({0.5, 0.0, 0.1});
  leggo::locomotion::LocomotionOutput out;
  for (int k = 0; k < 1600; ++k) engine.tick(1.0 / 800, out);  // past the start
  for (auto _ : state) {
    engine.tick(1.0 / 800, out);
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK_CAPTURE(SteadyTick, tripod, "tripod");
BENCHMARK_CAPTURE(SteadyTick, wave, "wave");

void TickWithNewCommand(benchmark::State& state) {
  leggo::locomotion::LocomotionEngine engine(setup().robot, setup().controller.locomotion, setup().gaits, "tripod");
  leggo::locomotion::LocomotionOutput out;
  engine.setTwist({0.5, 0.0, 0.0});
  for (int k = 0; k < 1600; ++k) engine.tick(1.0 / 800, out);
  double vx = 0.5;
  for (auto _ : state) {
    vx = vx > 0.6 ? 0.4 : vx + 1e-4;  // a different command every tick (teleop at 800 Hz)
    engine.setTwist({vx, 0.0, 0.0});
    engine.tick(1.0 / 800, out);
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK(TickWithNewCommand);

// A turning joystick: every tick a command in a new direction. Walkable
// commands cost one IK check of every leg's step; clamped ones a bisection.
void TickWithNewDirection(benchmark::State& state) {
  const double vx = static_cast<double>(state.range(0)) / 100.0;
  leggo::locomotion::LocomotionEngine engine(setup().robot, setup().controller.locomotion, setup().gaits, "tripod");
  leggo::locomotion::LocomotionOutput out;
  engine.setTwist({vx, 0.0, 0.0});
  for (int k = 0; k < 1600; ++k) engine.tick(1.0 / 800, out);
  double wz = 0.0;
  bool clamped = false;
  for (auto _ : state) {
    wz = wz > 0.3 ? -0.3 : wz + 1e-4;
    engine.setTwist({vx, 0.0, wz});
    engine.tick(1.0 / 800, out);
    clamped = clamped || out.limit.clamped();
    benchmark::DoNotOptimize(out);
  }
  state.SetLabel(clamped ? "clamped" : "walkable");
}
BENCHMARK(TickWithNewDirection)->Arg(20)->Arg(60);

}  // namespace

BENCHMARK_MAIN();
