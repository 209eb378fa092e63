#include "leggo/control/stance_force_solver.hpp"
#include "leggo/model/math.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <algorithm>

namespace leggo::control {

using model::skew;

const char* toString(StanceStatus s) {
  switch (s) {
    case StanceStatus::Balanced: return "balanced";
    case StanceStatus::BestEffort: return "best_effort";
    case StanceStatus::Unbalanceable: return "unbalanceable";
    case StanceStatus::NoStance: return "no_stance";
  }
  return "unknown";
}

namespace {

// One damped least-squares solve, f_i = D_i A_iᵀ (Σ A_j D_j A_jᵀ + λ² I)⁻¹ W,
// with D_i = diag(axis_weight_i) (zero for a foot without load).
void solveWeighted(const StanceForceInput& in, const std::array<Eigen::Vector3d, model::kNumLegs>& axis_weight,
                   double damping, const Eigen::Matrix<double, 6, 1>& wrench, StanceForces& out) {
  using Block = Eigen::Matrix<double, 6, 3>;
  std::array<Block, model::kNumLegs> a;  // each foot's columns of A
  Eigen::Matrix<double, 6, 6> ada = Eigen::Matrix<double, 6, 6>::Zero();
  out.legs = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    a[i].topRows<3>().setIdentity();
    a[i].bottomRows<3>() = skew(in.foot[i] - in.com);
    if (axis_weight[i].z() > 0.0) {
      ada += a[i] * axis_weight[i].asDiagonal() * a[i].transpose();
      ++out.legs;
    }
  }
  ada.diagonal().array() += damping * damping;
  const Eigen::Matrix<double, 6, 1> y = ada.ldlt().solve(wrench);
  for (std::size_t i = 0; i < a.size(); ++i) {
    out.force[i] = axis_weight[i].z() > 0.0 ? Eigen::Vector3d(axis_weight[i].asDiagonal() * (a[i].transpose() * y))
                                            : Eigen::Vector3d::Zero();
  }
}

}  // namespace

StanceForces solveStanceForces(const StanceForceInput& in, const StanceForceParams& params) {
  StanceForces out;
  for (auto& f : out.force) f.setZero();
  std::array<double, model::kNumLegs> weight = in.weight;
  for (auto& w : weight) w = std::max(0.0, w);
  Eigen::Matrix<double, 6, 1> wrench;
  wrench.head<3>() = in.mass * (in.acceleration - in.gravity) + in.force;
  wrench.tail<3>() = in.moment;
  const Eigen::Vector3d up = -in.gravity.normalized();

  // The minimum-norm solution may ask a foot to pull on the ground; a foot
  // cannot, so it is released and the rest solved again (an active set, at
  // most one pass per foot).
  bool released = false;
  for (int pass = 0; pass < model::kNumLegs; ++pass) {
    std::array<Eigen::Vector3d, model::kNumLegs> axis;
    for (std::size_t i = 0; i < axis.size(); ++i) axis[i] = Eigen::Vector3d::Constant(weight[i]);
    solveWeighted(in, axis, params.damping, wrench, out);
    if (out.legs == 0) return out;
    // Second solve: horizontal forces shared in proportion to each foot's
    // normal load, so a lightly loaded foot is not asked to grip as hard as a
    // loaded one (the plain minimum-norm split shares them equally).
    double mean_normal = 0.0, worst_grip = 0.0;  // worst: tangential / normal force of a foot
    for (std::size_t i = 0; i < axis.size(); ++i) {
      if (weight[i] <= 0.0) continue;
      const double normal = out.force[i].dot(up);
      mean_normal += normal;
      const double tangential = (out.force[i] - normal * up).norm();
      worst_grip = std::max(worst_grip, normal > 0.0 ? tangential / normal : 1e9);
    }
    mean_normal /= out.legs;
    // Skipped while every foot is well inside its friction cone (under half
    // of it): sharing would change nothing that matters.
    if (mean_normal > 0.0 && worst_grip > 0.5 * params.friction) {
      for (std::size_t i = 0; i < axis.size(); ++i) {
        if (weight[i] <= 0.0) continue;
        const double share = std::clamp(out.force[i].dot(up) / mean_normal, 0.01, 10.0);
        axis[i].x() = axis[i].y() = weight[i] * share;
      }
      solveWeighted(in, axis, params.damping, wrench, out);
    }
    int worst = -1;
    double lowest = -1e-9;
    for (std::size_t i = 0; i < weight.size(); ++i) {
      const double push = out.force[i].dot(up);
      if (weight[i] > 0.0 && push < lowest) {
        lowest = push;
        worst = static_cast<int>(i);
      }
    }
    if (worst < 0) break;
    weight[static_cast<std::size_t>(worst)] = 0.0;
    released = true;
  }

  Eigen::Vector3d total_force = Eigen::Vector3d::Zero(), total_moment = Eigen::Vector3d::Zero();
  bool slipping = false;
  for (std::size_t i = 0; i < weight.size(); ++i) {
    if (weight[i] <= 0.0) continue;
    const Eigen::Vector3d& f = out.force[i];
    total_force += f;
    total_moment += (in.foot[i] - in.com).cross(f);
    const double normal = f.dot(up);
    slipping = slipping || (f - normal * up).norm() > params.friction * normal;
  }
  out.residual_force = (total_force - wrench.head<3>()).norm();
  out.residual_moment = (total_moment - wrench.tail<3>()).norm();
  const bool met = out.residual_force <= params.tolerance && out.residual_moment <= params.tolerance;
  if (out.legs == 0) {
    out.status = StanceStatus::NoStance;
  } else if (met && !slipping) {
    out.status = StanceStatus::Balanced;
  } else if (released || (met && slipping)) {
    out.status = StanceStatus::Unbalanceable;
  } else {
    out.status = StanceStatus::BestEffort;
  }
  return out;
}

}  // namespace leggo::control
