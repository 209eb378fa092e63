// Cost of one centroidal MPC solve for Bruce (condensing the dynamics,
// building the pyramids, the dense QP), with its median and 99th
// percentile over the run: a walking tripod (16 steps of 30 ms, duty 0.5 at
// 1.77 Hz) and a running one (16 steps of 20 ms, duty 0.4 at 2.5 Hz, with
// flight phases), each from a body moving at the gait's speed.
// Run: build/bench/bench_centroidal_mpc (beside a `leggo run` for the
// figure issue 33 asks for: the simulator running on the same two cores).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

#include "mpc_fixtures.hpp"

namespace {

namespace control = leggo::control;

using leggo::test::bruce;

struct Case {
  control::CentroidalMpcModel model;
  control::CentroidalMpcInput input;
};

// Tripod A (FL, RL, MR) in stance from phase 0, tripod B from 0.5; each
// stance foot under its hip where the body will be half a stance later.
Case tripod(double frequency, double duty, double speed, double dt) {
  Case c;
  c.model = leggo::test::bruceMpcModel(16, dt);  // as the tests set it up
  control::CentroidalMpcInput& in = c.input;
  const double height = bruce().stance_height;
  in.now.position = {0.0, 0.0, height};
  in.now.velocity = {speed, 0.0, 0.0};
  for (std::size_t k = 0; k < 16; ++k) {
    const double t = (static_cast<double>(k) + 0.5) * dt;
    in.reference[k].position = {speed * (static_cast<double>(k) + 1.0) * dt, 0.0, height};
    in.reference[k].velocity = {speed, 0.0, 0.0};
    for (std::size_t leg = 0; leg < 6; ++leg) {
      const double offset = leg % 2 == 0 ? 0.0 : 0.5;
      const double cycles = t * frequency - offset;
      in.contact[k][leg] = cycles - std::floor(cycles) < duty;
      const double touchdown = (std::floor(cycles) + offset) / frequency;
      const Eigen::Vector3d nominal = bruce().legs[leg].nominal_foothold;
      in.foot[k][leg] = {speed * (touchdown + 0.5 * duty / frequency) + nominal.x(), nominal.y(), 0.0};
    }
  }
  return c;
}

void solve(benchmark::State& state, const Case& c) {
  control::CentroidalMpcData data(c.model);
  std::vector<double> micros;
  micros.reserve(1 << 20);
  int unknowns = 0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    const control::CentroidalMpcResult& r = control::solveCentroidalMpc(c.model, c.input, data);
    const auto end = std::chrono::steady_clock::now();
    if (micros.size() < micros.capacity()) micros.push_back(std::chrono::duration<double, std::micro>(end - start).count());
    unknowns = r.unknowns;
    if (r.status != control::QpStatus::Solved) state.SkipWithError(control::toString(r.status));
  }
  std::sort(micros.begin(), micros.end());
  const auto at = [&](double share) { return micros[static_cast<std::size_t>(share * static_cast<double>(micros.size() - 1))]; };
  state.counters["p50_us"] = at(0.5);
  state.counters["p99_us"] = at(0.99);
  state.counters["unknowns"] = unknowns;
}

void walkingTripod(benchmark::State& state) { solve(state, tripod(1.77, 0.5, 0.5, 0.03)); }
void runningTripod(benchmark::State& state) { solve(state, tripod(2.5, 0.4, 1.8, 0.02)); }
BENCHMARK(walkingTripod)->Unit(benchmark::kMicrosecond)->MinTime(2.0);
BENCHMARK(runningTripod)->Unit(benchmark::kMicrosecond)->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
