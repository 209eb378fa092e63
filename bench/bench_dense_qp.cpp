// Cost of one dense QP solve of the size a centroidal model predictive
// controller poses: the forces of three stance feet over a horizon of 10 or
// 16 steps (90 or 144 unknowns), each foot in a friction pyramid with a
// bounded normal force (6 rows a foot and step), and a dense cost like the
// one condensing the dynamics over the horizon leaves.
// Run: build/bench/bench_dense_qp
#include <benchmark/benchmark.h>

#include <Eigen/Dense>
#include <random>

#include "leggo/control/dense_qp.hpp"

namespace {

struct ForcePlan {
  Eigen::MatrixXd H, E, C;
  Eigen::VectorXd g, e, c;
};

// The cost ties every force to every other (as condensed dynamics do), and
// asks for a little more than the pyramids allow, so some faces are active.
ForcePlan forcePlan(int steps, int feet, unsigned seed) {
  const int n = 3 * feet * steps;
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  ForcePlan p;
  Eigen::MatrixXd b(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) b(i, j) = normal(rng);
  p.H = b.transpose() * b / n + 1e-3 * Eigen::MatrixXd::Identity(n, n);
  p.g.resize(n);
  for (int i = 0; i < n; ++i) p.g(i) = (i % 3 == 2 ? -150.0 : 60.0) * (1.0 + 0.3 * normal(rng));
  p.E.resize(0, n);
  p.e.resize(0);
  const double mu = 0.6, most = 400.0;
  p.C = Eigen::MatrixXd::Zero(6 * feet * steps, n);
  p.c = Eigen::VectorXd::Zero(6 * feet * steps);
  for (int f = 0; f < feet * steps; ++f) {
    const int row = 6 * f, col = 3 * f;
    p.C.block(row, col, 6, 3) << -1, 0, mu, 1, 0, mu, 0, -1, mu, 0, 1, mu, 0, 0, 1, 0, 0, -1;
    p.c(row + 5) = -most;
  }
  return p;
}

void solveForcePlan(benchmark::State& state) {
  const ForcePlan p = forcePlan(static_cast<int>(state.range(0)), 3, 5);
  leggo::control::DenseQp qp(static_cast<int>(p.H.rows()), static_cast<int>(p.C.rows()));
  int active = 0;
  for (auto _ : state) {
    const leggo::control::QpResult r = qp.solve(p.H, p.g, p.E, p.e, p.C, p.c);
    active = r.active;
    benchmark::DoNotOptimize(r);
  }
  state.counters["unknowns"] = static_cast<double>(p.H.rows());
  state.counters["active"] = active;
}
BENCHMARK(solveForcePlan)->Arg(10)->Arg(16)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
