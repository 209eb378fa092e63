// The dense QP solver against two independent checks: on small problems,
// an exhaustive solve (every subset of the inequalities taken as equalities,
// the KKT system solved by Eigen's LU, the one subset whose point is
// feasible with non-negative multipliers kept); on problems of the model
// predictive controller's size, the optimality conditions themselves.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <optional>
#include <random>

#include "leggo/control/dense_qp.hpp"
#include "leggo/diagnostics/alloc_counter.hpp"

namespace leggo::control {
namespace {

struct Problem {
  Eigen::MatrixXd H, E, C;
  Eigen::VectorXd g, e, c;
};

// Strictly convex, with a point strictly inside the inequalities (and on
// the equalities), so feasible; the unconstrained minimum usually is not.
Problem randomProblem(std::mt19937& rng, int n, int me, int mi) {
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> margin(0.0, 0.5);
  const auto gauss = [&](int rows, int cols) {
    Eigen::MatrixXd m(rows, cols);
    for (int i = 0; i < rows; ++i)
      for (int j = 0; j < cols; ++j) m(i, j) = normal(rng);
    return m;
  };
  Problem p;
  const Eigen::MatrixXd a = gauss(n, n);
  p.H = a.transpose() * a + 0.1 * Eigen::MatrixXd::Identity(n, n);
  p.g = 3.0 * gauss(n, 1);
  const Eigen::VectorXd inside = gauss(n, 1);
  p.E = gauss(me, n);
  p.e = p.E * inside;
  p.C = gauss(mi, n);
  p.c = p.C * inside;
  for (int i = 0; i < mi; ++i) p.c(i) -= margin(rng);
  return p;
}

double objective(const Problem& p, const Eigen::VectorXd& x) { return 0.5 * x.dot(p.H * x) + p.g.dot(x); }

// Every active set: the KKT system [H −Aᵀ; A 0] [x; λ] = [−g; b] for the
// equalities and the chosen inequalities; the answer is the point that
// satisfies all the inequalities with every chosen multiplier ≥ 0.
std::optional<Eigen::VectorXd> exhaustive(const Problem& p) {
  const auto n = p.H.rows(), me = p.E.rows(), mi = p.C.rows();
  std::optional<Eigen::VectorXd> best;
  for (long set = 0; set < (1L << mi); ++set) {
    std::vector<long> rows;
    for (long i = 0; i < mi; ++i)
      if ((set >> i) & 1) rows.push_back(i);
    const auto m = me + static_cast<long>(rows.size());
    if (m > n) continue;
    Eigen::MatrixXd A(m, n);
    Eigen::VectorXd b(m);
    A.topRows(me) = p.E;
    b.head(me) = p.e;
    for (std::size_t k = 0; k < rows.size(); ++k) {
      A.row(me + static_cast<long>(k)) = p.C.row(rows[k]);
      b(me + static_cast<long>(k)) = p.c(rows[k]);
    }
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + m, n + m);
    K.topLeftCorner(n, n) = p.H;
    K.topRightCorner(n, m) = -A.transpose();
    K.bottomLeftCorner(m, n) = A;
    Eigen::VectorXd rhs(n + m);
    rhs << -p.g, b;
    const Eigen::FullPivLU<Eigen::MatrixXd> lu(K);
    if (!lu.isInvertible()) continue;
    const Eigen::VectorXd sol = lu.solve(rhs);
    const Eigen::VectorXd x = sol.head(n);
    if (m > me && sol.tail(m - me).minCoeff() < -1e-9) continue;
    if (mi > 0 && (p.C * x - p.c).minCoeff() < -1e-9) continue;
    if (!best || objective(p, x) < objective(p, *best)) best = x;
  }
  return best;
}

QpResult solve(DenseQp& qp, const Problem& p) { return qp.solve(p.H, p.g, p.E, p.e, p.C, p.c); }

TEST(DenseQp, MatchesAnExhaustiveSolveOnAHundredRandomFeasibleProblems) {
  std::mt19937 rng(7);
  DenseQp qp(6, 10);
  int constrained = 0;
  for (int k = 0; k < 100; ++k) {
    const int n = 2 + k % 5, me = k % 3 == 0 ? 1 : 0, mi = 2 + k % 7;
    const Problem p = randomProblem(rng, n, me, mi);
    const std::optional<Eigen::VectorXd> reference = exhaustive(p);
    ASSERT_TRUE(reference.has_value()) << "problem " << k;
    const QpResult r = solve(qp, p);
    ASSERT_EQ(r.status, QpStatus::Solved) << "problem " << k;
    EXPECT_LE((qp.solution() - *reference).cwiseAbs().maxCoeff(), 1e-6) << "problem " << k;
    EXPECT_NEAR(r.objective, objective(p, *reference), 1e-6 * (1.0 + std::abs(r.objective))) << "problem " << k;
    if (r.active > me) ++constrained;
  }
  EXPECT_GE(constrained, 50);  // most answers lie on inequalities, not at the free minimum
}

// A foot's force nearest to a wish outside its friction pyramid, with its
// normal force bounded: the pyramid's four faces meet at the origin (the
// degenerate corner a swing foot's zero force sits at).
TEST(DenseQp, FindsTheNearestForceInAFrictionPyramid) {
  const double mu = 0.6, most = 200.0;
  Problem p;
  p.H = Eigen::MatrixXd::Identity(3, 3);
  p.E.resize(0, 3);
  p.e.resize(0);
  p.C.resize(6, 3);
  p.C << -1, 0, mu, 1, 0, mu, 0, -1, mu, 0, 1, mu, 0, 0, 1, 0, 0, -1;
  p.c.resize(6);
  p.c << 0, 0, 0, 0, 0, -most;
  DenseQp qp(3, 7);
  for (const Eigen::Vector3d& wish : {Eigen::Vector3d(100, 0, 50), Eigen::Vector3d(30, -80, 10),
                                     Eigen::Vector3d(0, 0, -40), Eigen::Vector3d(5, 5, 400),
                                     Eigen::Vector3d(-300, 200, 250)}) {
    p.g = -wish;
    const std::optional<Eigen::VectorXd> reference = exhaustive(p);
    ASSERT_TRUE(reference.has_value());
    ASSERT_EQ(solve(qp, p).status, QpStatus::Solved) << wish.transpose();
    EXPECT_LE((qp.solution() - *reference).cwiseAbs().maxCoeff(), 1e-9) << wish.transpose();
  }
  p.C.conservativeResize(7, 3);  // fz ≤ 0, twice over, beside fz ≥ 0: only the origin is left
  p.c.conservativeResize(7);
  p.C.row(5) << 0, 0, -1;
  p.c(5) = 0.0;
  p.C.row(6) << 0, 0, -1;
  p.c(6) = 0.0;
  p.g = -Eigen::Vector3d(100, -50, 80);
  ASSERT_EQ(solve(qp, p).status, QpStatus::Solved);
  EXPECT_LE(qp.solution().cwiseAbs().maxCoeff(), 1e-9);
}

// The optimality conditions: Hx + g = Eᵀλ_E + Cᵀλ_C, Ex = e, Cx ≥ c,
// λ_C ≥ 0, and λ_C,i (C x − c)_i = 0.
void expectOptimal(const DenseQp& qp, const Problem& p, double tolerance) {
  const Eigen::VectorXd x = qp.solution();
  const auto me = p.E.rows();
  const Eigen::VectorXd lambda = qp.multipliers();
  const Eigen::VectorXd le = lambda.head(me), lc = lambda.tail(p.C.rows());
  const Eigen::VectorXd stationarity = p.H * x + p.g - p.E.transpose() * le - p.C.transpose() * lc;
  const double scale = 1.0 + p.g.cwiseAbs().maxCoeff();
  EXPECT_LE(stationarity.cwiseAbs().maxCoeff(), tolerance * scale);
  if (me > 0) {
    EXPECT_LE((p.E * x - p.e).cwiseAbs().maxCoeff(), tolerance);
  }
  const Eigen::VectorXd slack = p.C * x - p.c;
  EXPECT_GE(slack.minCoeff(), -tolerance);
  EXPECT_GE(lc.minCoeff(), 0.0);
  EXPECT_LE(lc.cwiseProduct(slack).cwiseAbs().maxCoeff(), tolerance * scale);
}

TEST(DenseQp, MeetsTheOptimalityConditionsOnProblemsOfTheControllersSize) {
  std::mt19937 rng(11);
  DenseQp qp(120, 260);
  for (int k = 0; k < 10; ++k) {
    const Problem p = randomProblem(rng, 90 + 3 * k, 6, 180 + 8 * k);
    const QpResult r = solve(qp, p);
    ASSERT_EQ(r.status, QpStatus::Solved) << "problem " << k;
    EXPECT_GT(r.active, 6) << "problem " << k;
    expectOptimal(qp, p, 1e-7);
  }
}

TEST(DenseQp, ASolveAllocatesNothing) {
  std::mt19937 rng(3);
  DenseQp qp(120, 260);
  const Problem p = randomProblem(rng, 120, 6, 254);
  ASSERT_EQ(solve(qp, p).status, QpStatus::Solved);  // warm: nothing left to size
  const Problem smaller = randomProblem(rng, 60, 0, 150);
  const diagnostics::AllocationCounter counter;
  const QpResult big = solve(qp, p);
  const QpResult small = solve(qp, smaller);
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_EQ(big.status, QpStatus::Solved);
  EXPECT_EQ(small.status, QpStatus::Solved);
}

TEST(DenseQp, SaysWhyItHasNoAnswer) {
  DenseQp qp(2, 4);
  Problem p;
  p.H = Eigen::Matrix2d::Identity();
  p.g = Eigen::Vector2d(1.0, -1.0);
  p.E.resize(0, 2);
  p.e.resize(0);
  p.C.resize(2, 2);
  p.C << 1, 0, -1, 0;  // x ≥ 1 and x ≤ 0
  p.c = Eigen::Vector2d(1.0, 0.0);
  EXPECT_EQ(solve(qp, p).status, QpStatus::Infeasible);
  p.C.resize(0, 2);
  p.c.resize(0);
  p.E.resize(2, 2);
  p.E << 1, 1, 2, 2;  // x + y = 1 and x + y = 2
  p.e = Eigen::Vector2d(1.0, 4.0);
  EXPECT_EQ(solve(qp, p).status, QpStatus::Infeasible);
  p.e(1) = 2.0;  // the same line twice: redundant, not infeasible
  ASSERT_EQ(solve(qp, p).status, QpStatus::Solved);
  EXPECT_NEAR(qp.solution().sum(), 1.0, 1e-12);
  p.H(1, 1) = -1.0;
  EXPECT_EQ(solve(qp, p).status, QpStatus::NotConvex);
  p.H(1, 1) = 1.0;
  p.g(0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(solve(qp, p).status, QpStatus::BadInput);
  p.g(0) = 1.0;
  p.e.resize(1);
  EXPECT_EQ(solve(qp, p).status, QpStatus::BadInput);  // two rows of E, one e
  const Eigen::MatrixXd big = Eigen::MatrixXd::Identity(3, 3);
  const Eigen::VectorXd three = Eigen::VectorXd::Zero(3);
  const Eigen::MatrixXd none(0, 3);
  const Eigen::VectorXd empty(0);
  EXPECT_EQ(qp.solve(big, three, none, empty, none, empty).status, QpStatus::TooLarge);
  EXPECT_STREQ(toString(QpStatus::TooLarge), "too large");
}

}  // namespace
}  // namespace leggo::control
