#include "leggo/control/dense_qp.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

namespace leggo::control {

const char* toString(QpStatus s) {
  switch (s) {
    case QpStatus::Solved: return "solved";
    case QpStatus::Infeasible: return "infeasible";
    case QpStatus::NotConvex: return "not convex";
    case QpStatus::TooLarge: return "too large";
    case QpStatus::BadInput: return "bad input";
    case QpStatus::IterationLimit: return "iteration limit";
  }
  return "?";
}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// A normal whose part outside the active normals' span is below this share
// of its length (squared) lies in that span: adding it would make R singular.
constexpr double kDependent = 1e3 * std::numeric_limits<double>::epsilon();

}  // namespace

DenseQp::DenseQp(int max_variables, int max_constraints, QpSettings settings)
    : max_n_(std::max(max_variables, 1)), max_m_(std::max(max_constraints, 0)), settings_(settings) {
  L_.setZero(max_n_, max_n_);
  J_.setZero(max_n_, max_n_);
  R_.setZero(max_n_, max_n_);
  for (Eigen::VectorXd* v : {&x_, &np_, &d_, &z_, &r_, &u_}) v->setZero(max_n_);
  for (Eigen::VectorXd* v : {&lambda_, &slack_, &row_norm_}) v->setZero(std::max(max_m_, 1));
  active_.assign(static_cast<std::size_t>(max_n_), -1);
  in_set_.assign(static_cast<std::size_t>(std::max(max_m_, 1)), 0);
}

QpResult DenseQp::solve(const Eigen::Ref<const Eigen::MatrixXd>& H, const Eigen::Ref<const Eigen::VectorXd>& g,
                        const Eigen::Ref<const Eigen::MatrixXd>& E, const Eigen::Ref<const Eigen::VectorXd>& e,
                        const Eigen::Ref<const Eigen::MatrixXd>& C, const Eigen::Ref<const Eigen::VectorXd>& c) {
  QpResult result;
  const auto n = H.rows();
  const bool shapes = n >= 1 && H.cols() == n && g.size() == n && (E.rows() == 0 || E.cols() == n) &&
                      e.size() == E.rows() && (C.rows() == 0 || C.cols() == n) && c.size() == C.rows();
  n_ = me_ = mi_ = q_ = 0;
  if (!shapes) return result;  // BadInput
  if (n > max_n_ || E.rows() + C.rows() > max_m_) {
    result.status = QpStatus::TooLarge;
    return result;
  }
  if (!H.allFinite() || !g.allFinite() || !E.allFinite() || !e.allFinite() || !C.allFinite() || !c.allFinite())
    return result;  // BadInput
  n_ = static_cast<int>(n);
  me_ = static_cast<int>(E.rows());
  mi_ = static_cast<int>(C.rows());
  lambda_.head(me_ + mi_).setZero();
  if (!factorise(H)) {
    result.status = QpStatus::NotConvex;
    return result;
  }
  // The unconstrained minimum: x = −H⁻¹ g = −J Jᵀ g.
  d_.head(n_).noalias() = J_.topLeftCorner(n_, n_).transpose() * g;
  x_.head(n_).noalias() = J_.topLeftCorner(n_, n_) * d_.head(n_);
  x_.head(n_) = -x_.head(n_);
  std::fill(in_set_.begin(), in_set_.end(), 0);
  if (!addEqualities(E, e)) {
    result.status = QpStatus::Infeasible;
    return result;
  }
  result.status = addInequalities(C, c, result.iterations);
  for (int j = 0; j < q_; ++j) lambda_(active_[static_cast<std::size_t>(j)]) = u_(j);
  np_.head(n_).noalias() = H * x_.head(n_);  // H is symmetric: Hx from its columns
  result.objective = 0.5 * x_.head(n_).dot(np_.head(n_)) + g.dot(x_.head(n_));
  result.active = q_;
  return result;
}

// H = L Lᵀ by columns (reading H's lower triangle), then J = L⁻ᵀ, column by
// column from Lᵀ j = e_k (upper triangular: column k has rows 0 … k only).
bool DenseQp::factorise(const Eigen::Ref<const Eigen::MatrixXd>& H) {
  const int n = n_;
  const double scale = H.diagonal().cwiseAbs().maxCoeff();
  for (int j = 0; j < n; ++j) {
    auto column = L_.col(j).segment(j, n - j);
    column = H.col(j).segment(j, n - j);
    if (j > 0) {
      np_.head(j) = L_.row(j).head(j).transpose();
      column.noalias() -= L_.block(j, 0, n - j, j) * np_.head(j);
    }
    const double pivot = column(0);
    if (!(pivot > kDependent * scale)) return false;
    column(0) = std::sqrt(pivot);
    column.tail(n - j - 1) /= column(0);
  }
  J_.topLeftCorner(n, n).setZero();
  for (int k = 0; k < n; ++k) {
    J_(k, k) = 1.0;
    L_.topLeftCorner(k + 1, k + 1).transpose().triangularView<Eigen::Upper>().solveInPlace(
        J_.col(k).head(k + 1));
  }
  return true;
}

// For the normal in np_: d = Jᵀ n; the primal direction z = J₂ d₂ (the part
// of H⁻¹ n the active constraints leave free); the dual one r = R⁻¹ d₁ (how
// the active multipliers change per unit of the new one).
void DenseQp::directions() {
  const int n = n_, q = q_;
  d_.head(n).noalias() = J_.topLeftCorner(n, n).transpose() * np_.head(n);
  if (q < n)
    z_.head(n).noalias() = J_.block(0, q, n, n - q) * d_.segment(q, n - q);
  else
    z_.head(n).setZero();
  r_.head(q) = d_.head(q);
  R_.topLeftCorner(q, q).triangularView<Eigen::Upper>().solveInPlace(r_.head(q));
}

bool DenseQp::addEqualities(const Eigen::Ref<const Eigen::MatrixXd>& E, const Eigen::Ref<const Eigen::VectorXd>& e) {
  for (int k = 0; k < me_; ++k) {
    np_.head(n_) = E.row(k).transpose();
    const double norm = np_.head(n_).norm();
    const double s = np_.head(n_).dot(x_.head(n_)) - e(k);
    directions();
    const double free = d_.segment(q_, n_ - q_).squaredNorm();
    if (!(free > kDependent * d_.head(n_).squaredNorm())) {
      // In the span of those already held: redundant if it holds, else none can.
      if (std::abs(s) <= settings_.tolerance * (norm + std::abs(e(k)))) continue;
      return false;
    }
    const double t = -s / free;
    x_.head(n_) += t * z_.head(n_);
    u_.head(q_) -= t * r_.head(q_);
    u_(q_) = t;
    addToActiveSet(k);
  }
  return true;
}

// The most violated inequality by its normalised slack, or −1 when every one
// holds to the tolerance.
int DenseQp::mostViolated(const Eigen::Ref<const Eigen::MatrixXd>& C, const Eigen::Ref<const Eigen::VectorXd>& c) {
  slack_.head(mi_).noalias() = C * x_.head(n_);
  int worst = -1;
  double lowest = 0.0;
  for (int i = 0; i < mi_; ++i) {
    if (in_set_[static_cast<std::size_t>(i)] != 0) continue;
    const double norm = row_norm_(i);
    const double s = slack_(i) - c(i);
    if (norm == 0.0) {
      if (s < -settings_.tolerance * (1.0 + std::abs(c(i)))) return -2;  // 0 ≥ c_i cannot hold
      continue;
    }
    const double sigma = s / norm;
    if (sigma >= -settings_.tolerance * (1.0 + std::abs(c(i)) / norm)) continue;
    if (worst < 0 || sigma < lowest) {
      worst = i;
      lowest = sigma;
    }
  }
  return worst;
}

QpStatus DenseQp::addInequalities(const Eigen::Ref<const Eigen::MatrixXd>& C,
                                  const Eigen::Ref<const Eigen::VectorXd>& c, int& iterations) {
  for (int i = 0; i < mi_; ++i) row_norm_(i) = C.row(i).norm();
  const int limit = settings_.iterations_per_size * (n_ + me_ + mi_);
  for (;;) {
    const int p = mostViolated(C, c);
    if (p == -1) return QpStatus::Solved;
    if (p == -2) return QpStatus::Infeasible;
    np_.head(n_) = C.row(p).transpose();
    double s = np_.head(n_).dot(x_.head(n_)) - c(p);
    double added = 0.0;  // the new constraint's multiplier so far
    for (;;) {
      if (++iterations > limit) return QpStatus::IterationLimit;
      directions();
      // Partial step: the largest the new multiplier may grow before an
      // active inequality's multiplier reaches 0 (that one is then dropped).
      double t1 = kInf;
      int leaving = -1;
      for (int j = 0; j < q_; ++j) {
        if (active_[static_cast<std::size_t>(j)] < me_ || !(r_(j) > 0.0)) continue;
        const double ratio = u_(j) / r_(j);
        if (ratio < t1) {
          t1 = ratio;
          leaving = j;
        }
      }
      // Full step: the one that makes the new constraint hold with equality.
      const double free = d_.segment(q_, n_ - q_).squaredNorm();
      const double t2 = free > kDependent * d_.head(n_).squaredNorm() ? -s / free : kInf;
      if (t1 == kInf && t2 == kInf) return QpStatus::Infeasible;
      if (t2 == kInf) {  // dependent on the active set: a step in the dual alone
        u_.head(q_) -= t1 * r_.head(q_);
        added += t1;
        dropFromActiveSet(leaving);
        continue;
      }
      const double t = std::min(t1, t2);
      x_.head(n_) += t * z_.head(n_);
      u_.head(q_) -= t * r_.head(q_);
      added += t;
      if (t2 <= t1) {
        u_(q_) = added;
        addToActiveSet(me_ + p);
        break;
      }
      dropFromActiveSet(leaving);
      s = np_.head(n_).dot(x_.head(n_)) - c(p);
    }
  }
}

void DenseQp::rotateColumnsOfJ(int a, int b, double cosine, double sine) {
  for (int i = 0; i < n_; ++i) {
    const double ja = J_(i, a), jb = J_(i, b);
    J_(i, a) = cosine * ja + sine * jb;
    J_(i, b) = -sine * ja + cosine * jb;
  }
}

// d (= Jᵀ n of the constraint joining) is rotated to zero below its entry
// q, J with it, and becomes R's new last column. Its multiplier is u_(q_).
void DenseQp::addToActiveSet(int constraint) {
  for (int i = n_ - 1; i > q_; --i) {
    const double a = d_(i - 1), b = d_(i);
    if (b == 0.0) continue;
    const double h = std::hypot(a, b);
    const double cosine = a / h, sine = b / h;
    d_(i - 1) = h;
    d_(i) = 0.0;
    rotateColumnsOfJ(i - 1, i, cosine, sine);
  }
  R_.col(q_).head(q_ + 1) = d_.head(q_ + 1);
  active_[static_cast<std::size_t>(q_)] = constraint;
  if (constraint >= me_) in_set_[static_cast<std::size_t>(constraint - me_)] = 1;
  ++q_;
}

// Removes R's column `position`; the Hessenberg part it leaves is rotated
// back to triangular by rows, and J's columns by the same rotations.
void DenseQp::dropFromActiveSet(int position) {
  const int leaving = active_[static_cast<std::size_t>(position)];
  if (leaving >= me_) in_set_[static_cast<std::size_t>(leaving - me_)] = 0;
  for (int j = position; j + 1 < q_; ++j) {
    R_.col(j).head(j + 2) = R_.col(j + 1).head(j + 2);
    u_(j) = u_(j + 1);
    active_[static_cast<std::size_t>(j)] = active_[static_cast<std::size_t>(j + 1)];
  }
  for (int j = position; j + 1 < q_; ++j) {
    const double a = R_(j, j), b = R_(j + 1, j);
    if (b == 0.0) continue;
    const double h = std::hypot(a, b);
    const double cosine = a / h, sine = b / h;
    for (int k = j; k + 1 < q_; ++k) {
      const double top = R_(j, k), bottom = R_(j + 1, k);
      R_(j, k) = cosine * top + sine * bottom;
      R_(j + 1, k) = -sine * top + cosine * bottom;
    }
    rotateColumnsOfJ(j, j + 1, cosine, sine);
  }
  --q_;
}

}  // namespace leggo::control
