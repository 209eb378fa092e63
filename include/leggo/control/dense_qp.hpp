#pragma once
// A dense convex quadratic programme solver for the controller's model
// predictive control: Goldfarb and Idnani's dual active-set method
// ("A numerically stable dual method for solving strictly convex quadratic
// programs", Math. Programming 27, 1983).
//
//     minimise  ½ xᵀ H x + gᵀ x   subject to   E x = e,   C x ≥ c
//
// H symmetric positive definite (strictly convex: a cost on every force the
// controller plans). Debian packages no real-time QP solver, so this one is
// ours. The dual method starts from the unconstrained minimum and adds the
// most violated constraint at a time, keeping the factorisation
// Jᵀ N = [R; 0] of the active constraints' normals N (J = L⁻ᵀ Q, H = L Lᵀ)
// up to date with Givens rotations, so each change to the active set costs
// O(n²) and the solve is exact (to rounding) when it ends: no iterations to a
// tolerance, no step sizes to tune.
//
// The workspace is sized once, for the largest problem it will see; a solve
// of any smaller one allocates nothing (the tick's rule: a test counts).
// Every matrix-matrix step is written out here, since Eigen's blocked
// products take their scratch from the heap.

#include <Eigen/Core>
#include <vector>

namespace leggo::control {

enum class QpStatus : unsigned char {
  Solved,          ///< x satisfies every constraint and is the minimum
  Infeasible,      ///< the constraints have no common point
  NotConvex,       ///< H is not (numerically) positive definite
  TooLarge,        ///< more variables or constraints than the workspace holds
  BadInput,        ///< sizes that disagree, or a value that is not finite
  IterationLimit,  ///< the active set changed more often than the limit allows
};
const char* toString(QpStatus s);

struct QpSettings {
  /// A constraint counts as met when C x − c ≥ −tolerance · (1 + |c_i|),
  /// the row normalised to unit length first (so the choice of units for a
  /// row does not matter).
  double tolerance = 1e-10;
  /// Changes to the active set allowed per variable and constraint.
  int iterations_per_size = 4;
};

struct QpResult {
  QpStatus status = QpStatus::BadInput;
  double objective = 0.0;  ///< ½ xᵀ H x + gᵀ x at x
  int active = 0;          ///< constraints active at x (equalities included)
  int iterations = 0;      ///< changes made to the active set
};

class DenseQp {
 public:
  /// A workspace for up to `max_variables` unknowns and `max_constraints`
  /// rows of E and C together. Allocates here, never in solve().
  DenseQp(int max_variables, int max_constraints, QpSettings settings = {});

  /// Solves the problem; E and C have H's column count (either may have no
  /// rows). The solution stays in solution() until the next solve.
  QpResult solve(const Eigen::Ref<const Eigen::MatrixXd>& H, const Eigen::Ref<const Eigen::VectorXd>& g,
                 const Eigen::Ref<const Eigen::MatrixXd>& E, const Eigen::Ref<const Eigen::VectorXd>& e,
                 const Eigen::Ref<const Eigen::MatrixXd>& C, const Eigen::Ref<const Eigen::VectorXd>& c);

  /// The last solve's x (its first n entries are the answer).
  Eigen::Ref<const Eigen::VectorXd> solution() const { return x_.head(n_); }
  /// The multiplier of each constraint at the last solve: equalities first
  /// (any sign), then inequalities (≥ 0; 0 for one that is inactive).
  Eigen::Ref<const Eigen::VectorXd> multipliers() const { return lambda_.head(me_ + mi_); }

 private:
  bool factorise(const Eigen::Ref<const Eigen::MatrixXd>& H);
  bool addEqualities(const Eigen::Ref<const Eigen::MatrixXd>& E, const Eigen::Ref<const Eigen::VectorXd>& e);
  QpStatus addInequalities(const Eigen::Ref<const Eigen::MatrixXd>& C, const Eigen::Ref<const Eigen::VectorXd>& c,
                           int& iterations);
  int mostViolated(const Eigen::Ref<const Eigen::MatrixXd>& C, const Eigen::Ref<const Eigen::VectorXd>& c);
  void directions();                 // d = Jᵀ n, z = J₂ d₂, r = R⁻¹ d₁ for the normal in np_
  void addToActiveSet(int constraint);
  void dropFromActiveSet(int position);
  void rotateColumnsOfJ(int a, int b, double cosine, double sine);

  int max_n_, max_m_;
  QpSettings settings_;
  int n_ = 0, me_ = 0, mi_ = 0, q_ = 0;  // sizes of this solve; q_: active constraints
  Eigen::MatrixXd L_, J_, R_;
  Eigen::VectorXd x_, np_, d_, z_, r_, u_, lambda_, slack_, row_norm_;
  std::vector<int> active_;  // constraint index per active position (equalities: 0 … me − 1)
  std::vector<char> in_set_;  // per inequality: whether it is active
};

}  // namespace leggo::control
