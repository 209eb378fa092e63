#pragma once
// Stance Force Solver: the ground reaction forces at the feet in stance that
// hold the body — total force m (a − g), zero moment about the centre of
// mass (the paper: CoM simplified to the body centre), plus the closed
// loop's body feedback wrench where there is one — as a damped
// least-squares solve of the stance feet's 3-D forces against the 6-D wrench.
//
// With A the 6 × 3n map from foot forces to the wrench about the CoM (rows:
// Σ f_i and Σ (r_i − c) × f_i) and W the required wrench, the solution
//     f = D Aᵀ (A D Aᵀ + λ² I)⁻¹ W
// minimises Σ f_iᵀ D_i⁻¹ f_i + |A f − W|²/λ², D = diag(D_i) per foot and
// axis. D_i = w_i I first, w_i each leg's share: 1 in stance, 0 in swing (no
// force), in between while a leg's load is handed over. A second solve
// scales each foot's horizontal weights by its normal load from the first,
// so lightly loaded feet are not asked to grip as hard as loaded ones. λ
// (damping) keeps the solve finite for one or two legs or collinear feet,
// where the wrench cannot be met: then the result is the best effort and the
// status says so. A foot the solution would have pull on the ground is
// released and the others solved again (active set), so every foot pushes.
// Fixed-size throughout: no allocation.

#include <Eigen/Core>
#include <array>

#include "leggo/model/robot_model.hpp"

namespace leggo::control {

enum class StanceStatus : unsigned char {
  Balanced,       ///< the wrench is met (to the tolerance) with every foot pushing
  BestEffort,     ///< the stance cannot meet the wrench (too few or collinear feet)
  Unbalanceable,  ///< met only by pulling on the ground or beyond friction: the CoM is outside the support
  NoStance,       ///< no foot carries load
};
const char* toString(StanceStatus s);

struct StanceForceParams {
  // From config/controller.yaml's tip_controller.solver (no defaults here).
  double damping = 0.0;            ///< λ
  double tolerance = 0.0;          ///< N and N·m: largest residual still "balanced"
  double friction = 0.0;           ///< Coulomb coefficient: tangential/normal force a foot may take
};

struct StanceForceInput {
  std::array<Eigen::Vector3d, model::kNumLegs> foot;  ///< body frame, m
  std::array<double, model::kNumLegs> weight{};       ///< [0, 1]: share of load a leg may take
  Eigen::Vector3d com = Eigen::Vector3d::Zero();      ///< body frame, m
  double mass = 0.0;                                  ///< kg
  Eigen::Vector3d gravity{0.0, 0.0, -model::kGravity};  ///< m/s², body frame
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();  ///< commanded CoM acceleration, m/s²
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   ///< N, body frame: asked beyond m (a − g) (body feedback)
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();  ///< N·m about the CoM, body frame (body feedback)
};

struct StanceForces {
  std::array<Eigen::Vector3d, model::kNumLegs> force;  ///< ground on foot, body frame, N
  StanceStatus status = StanceStatus::NoStance;
  double residual_force = 0.0;   ///< N, |Σ f − m (a − g)|
  double residual_moment = 0.0;  ///< N·m, |Σ (r − c) × f − moment|
  int legs = 0;                  ///< feet with non-zero weight
};

StanceForces solveStanceForces(const StanceForceInput& in, const StanceForceParams& params);

}  // namespace leggo::control
