#pragma once
// A centroidal model predictive controller: the ground reaction forces of
// the feet in contact over a horizon of steps, planned so that the body —
// one rigid body of the robot's mass and inertia — follows a reference
// state, within each foot's friction pyramid and normal force bounds.
//
// The model is the convex one of Di Carlo, Wensing, Katz, Bledt and Kim
// ("Dynamic Locomotion in the MIT Cheetah 3 Through Convex Model-Predictive
// Control", IROS 2018): roll and pitch small, so the attitude rates are the
// world angular velocity turned by the yaw alone and the world inertia is
// the body's turned by the yaw; the moment arms are the feet relative to
// the reference position of the centre of mass; the dynamics are then
// linear in the state s = (roll, pitch, yaw, p, ω, v) and the forces.
// Each step holds its forces (a zero-order hold), and the step is exact
// for that hold (the system is nilpotent: its exponential is a quadratic):
//     s_{k+1} = A_k s_k + B_k u_k + d,
//     A_k = I + dt [0 0 R_zᵀ(ψ_k) 0; 0 0 0 I; 0 0 0 0; 0 0 0 0],
//     B_k = [dt²/2 R_zᵀ M_i; dt²/2m I; dt M_i; dt/m I] for each foot i in
//           contact, M_i = I_w⁻¹ [r_i − p_ref]× (its moment per newton),
//     d   = (0, dt²/2 g, 0, dt g).
// (Euler's step, without the dt² terms, predicts a body in flight higher
// than it is by g dt²/2 a step, and its attitude a step late.)
// Condensed over the horizon (the states are eliminated, the forces of the
// feet in contact at each step are the unknowns), the cost
//     Σ_k (s_k − s_ref,k)ᵀ Q (s_k − s_ref,k) + (u_k − u_share)ᵀ W (u_k − u_share),
// u_share the vertical force that would hold the weight over the horizon
// were it shared alike by every foot at every step it is in contact, and
// the friction pyramids make a dense QP for DenseQp.
//
// The moment arms are taken about the reference, so a reference should start
// where the body is: a body moving away from it is predicted with a moment
// error of its offset times the weight (the tests start a rotation-check
// body still for that reason).
//
// The workspace (CentroidalMpcData) is sized for the horizon and six feet in
// contact at every step; a solve allocates nothing. The world frame is the
// estimator's; the ground under each foot is taken as level (its pyramid
// about world z).

#include <Eigen/Core>
#include <array>
#include <memory>

#include "leggo/control/dense_qp.hpp"
#include "leggo/model/robot_model.hpp"

namespace leggo::control {

inline constexpr int kMpcMaxSteps = 16;
inline constexpr int kMpcStateSize = 12;

struct CentroidalMpcModel {
  double mass = 0.0;                                  ///< kg, the whole robot
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  ///< kg·m², body frame, about the CoM
  int steps = 10;                                     ///< horizon, 1 … kMpcMaxSteps
  double dt = 0.0;                                    ///< s, one step of the horizon
  /// Cost per unit² of error in roll, pitch, yaw (rad), position (m),
  /// angular velocity (rad/s), velocity (m/s), in that order.
  std::array<double, kMpcStateSize> state_weight{};
  double force_weight = 0.0;      ///< cost per N² of each force component's distance from an equal share (u_share)
  double friction = 0.0;          ///< μ: the pyramid's |f_x|, |f_y| ≤ μ f_z
  double normal_force_min = 0.0;  ///< N, a foot in contact pushes at least this
  double normal_force_max = 0.0;  ///< N

  /// nullptr when the model can be solved, else what is wrong with it
  /// (the field and its allowed range).
  const char* problem() const;
};

/// The body's state in the world frame.
struct MpcState {
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();               ///< rad: roll, pitch, yaw
  Eigen::Vector3d position = Eigen::Vector3d::Zero();          ///< m, the CoM
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();  ///< rad/s, world frame
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();          ///< m/s, the CoM's
};

struct CentroidalMpcInput {
  MpcState now;
  std::array<MpcState, kMpcMaxSteps> reference;  ///< wanted after each step of the horizon
  /// Per step: which feet are on the ground, and where (world frame, m).
  std::array<std::array<bool, model::kNumLegs>, kMpcMaxSteps> contact{};
  std::array<std::array<Eigen::Vector3d, model::kNumLegs>, kMpcMaxSteps> foot{};
};

struct CentroidalMpcResult {
  std::array<Eigen::Vector3d, model::kNumLegs> force{};  ///< N, world frame, ground on foot, the first step's
  QpStatus status = QpStatus::BadInput;
  int unknowns = 0;  ///< forces × 3 over the horizon
  int active = 0;    ///< friction and force bounds met with equality
};

/// The workspace: the condensed prediction, the QP and its solver. Built
/// for one model, whose friction pyramids and force bounds it holds from
/// then on; solve with that model.
struct CentroidalMpcData {
  explicit CentroidalMpcData(const CentroidalMpcModel& model);  // throws std::invalid_argument

  int steps = 0;  ///< the horizon it was sized for: a model with more is refused (TooLarge)
  CentroidalMpcResult result;
  Eigen::MatrixXd prediction;  ///< 12·steps × unknowns: the states' response to the forces
  Eigen::VectorXd free;        ///< 12·steps: the states with no force (gravity alone)
  Eigen::VectorXd predicted;   ///< 12·steps: the states under the planned forces
  Eigen::MatrixXd weighted, hessian, pyramids;
  Eigen::VectorXd stacked_weight, gradient, bounds, error;
  Eigen::MatrixXd none;        ///< no equality constraints
  Eigen::VectorXd nothing;
  Eigen::Matrix3d inertia_inverse;
  std::array<int, kMpcMaxSteps + 1> first{};  ///< the first unknown of each step's forces
  std::unique_ptr<DenseQp> qp;
};

/// Plans the forces over the horizon; the first step's are the result.
/// Allocates nothing.
const CentroidalMpcResult& solveCentroidalMpc(const CentroidalMpcModel& model, const CentroidalMpcInput& in,
                                              CentroidalMpcData& data);

/// The forces the last solve of `in` planned for one step of the horizon,
/// per leg (world frame, N): zero for a foot not in contact then, and for
/// every foot when that solve did not succeed.
void plannedForces(const CentroidalMpcInput& in, const CentroidalMpcData& data, int step,
                   std::array<Eigen::Vector3d, model::kNumLegs>& force);

}  // namespace leggo::control
