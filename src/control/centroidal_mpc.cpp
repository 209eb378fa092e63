#include "leggo/control/centroidal_mpc.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>

namespace leggo::control {

namespace {

using State = Eigen::Matrix<double, kMpcStateSize, 1>;
using Transition = Eigen::Matrix<double, kMpcStateSize, kMpcStateSize>;
constexpr int kN = kMpcStateSize;
constexpr int kRowsPerForce = 6;  // four pyramid faces, the normal force's two bounds

bool finite(double v) { return std::isfinite(v); }

State pack(const MpcState& s) {
  State x;
  x << s.rpy, s.position, s.angular_velocity, s.velocity;
  return x;
}

Eigen::Matrix3d yawRotation(double yaw) {
  return Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

Eigen::Matrix3d skew(const Eigen::Vector3d& r) {
  Eigen::Matrix3d m;
  m << 0.0, -r.z(), r.y(), r.z(), 0.0, -r.x(), -r.y(), r.x(), 0.0;
  return m;
}

// The step's A_k: attitude from the world rate turned by the yaw, position
// from the velocity; the rates change only by the forces and gravity.
Transition transition(double dt, double yaw) {
  Transition a = Transition::Identity();
  a.block<3, 3>(0, 6) = dt * yawRotation(yaw).transpose();
  a.block<3, 3>(3, 9) = dt * Eigen::Matrix3d::Identity();
  return a;
}

}  // namespace

const char* CentroidalMpcModel::problem() const {
  if (!(mass > 0.0) || !finite(mass)) return "mass: must be a finite number > 0 kg";
  if (!inertia.allFinite() || !inertia.isApprox(inertia.transpose()) ||
      Eigen::LLT<Eigen::Matrix3d>(inertia).info() != Eigen::Success)
    return "inertia: must be symmetric positive definite (kg·m²)";
  if (steps < 1 || steps > kMpcMaxSteps) return "steps: must be 1 … 16";
  if (!(dt > 0.0) || !(dt <= 1.0)) return "dt: must be in (0, 1] s";
  for (double w : state_weight)
    if (!(w >= 0.0) || !finite(w)) return "state_weight: each must be a finite number ≥ 0";
  if (!(force_weight > 0.0) || !finite(force_weight)) return "force_weight: must be a finite number > 0 per N²";
  if (!(friction > 0.0) || !finite(friction)) return "friction: must be a finite number > 0";
  if (!(normal_force_min >= 0.0) || !(normal_force_max > normal_force_min) || !finite(normal_force_max))
    return "normal_force_min, normal_force_max: must satisfy 0 ≤ min < max (N), finite";
  return nullptr;
}

namespace {

// Each force in its pyramid |f_x|, |f_y| ≤ μ f_z, with min ≤ f_z ≤ max: the
// same rows for every force, block diagonal, so a solve with fewer forces
// takes the top-left corner. Built once, for every force the workspace holds.
void buildPyramids(const CentroidalMpcModel& model, CentroidalMpcData& d, int forces) {
  const double mu = model.friction;
  for (int f = 0; f < forces; ++f) {
    auto block = d.pyramids.block<kRowsPerForce, 3>(kRowsPerForce * f, 3 * f);
    block << -1.0, 0.0, mu, 1.0, 0.0, mu, 0.0, -1.0, mu, 0.0, 1.0, mu, 0.0, 0.0, 1.0, 0.0, 0.0, -1.0;
    d.bounds.segment<kRowsPerForce>(kRowsPerForce * f) << 0.0, 0.0, 0.0, 0.0, model.normal_force_min,
        -model.normal_force_max;
  }
}

}  // namespace

CentroidalMpcData::CentroidalMpcData(const CentroidalMpcModel& model) {
  if (const char* why = model.problem()) throw std::invalid_argument(std::string("centroidal MPC: ") + why);
  steps = model.steps;
  const int rows = kN * model.steps;
  const int unknowns = 3 * model::kNumLegs * model.steps;
  const int constraints = kRowsPerForce * model::kNumLegs * model.steps;
  prediction.setZero(rows, unknowns);
  weighted.setZero(rows, unknowns);
  hessian.setZero(unknowns, unknowns);
  pyramids.setZero(constraints, unknowns);
  free.setZero(rows);
  predicted.setZero(rows);
  error.setZero(rows);
  stacked_weight.resize(rows);
  for (int r = 0; r < rows; ++r) stacked_weight(r) = model.state_weight[static_cast<std::size_t>(r % kN)];
  gradient.setZero(unknowns);
  bounds.setZero(constraints);
  buildPyramids(model, *this, model::kNumLegs * model.steps);
  inertia_inverse = model.inertia.inverse();
  qp = std::make_unique<DenseQp>(unknowns, constraints);
}

namespace {

// The states with no force (`free`), and each state's response to every
// force before it (`prediction`, block lower triangular by step).
void predict(const CentroidalMpcModel& model, const CentroidalMpcInput& in, CentroidalMpcData& d) {
  const double dt = model.dt;
  const int unknowns = d.first[static_cast<std::size_t>(model.steps)];
  State s = pack(in.now);
  for (int k = 0; k < model.steps; ++k) {
    const auto step = static_cast<std::size_t>(k);
    const MpcState& at = k == 0 ? in.now : in.reference[step - 1];  // where the model is linearised
    const Transition a = transition(dt, at.rpy.z());
    s = a * s;
    const Eigen::Vector3d gravity(0.0, 0.0, -model::kGravity);
    s.segment<3>(3) += 0.5 * dt * dt * gravity;
    s.segment<3>(9) += dt * gravity;
    d.free.segment<kN>(kN * k) = s;
    const int before = d.first[step];
    if (k > 0)
      d.prediction.block(kN * k, 0, kN, before).noalias() =
          a.lazyProduct(d.prediction.block(kN * (k - 1), 0, kN, before));
    d.prediction.block(kN * k, before, kN, unknowns - before).setZero();
    const Eigen::Matrix3d turn = yawRotation(at.rpy.z());
    const Eigen::Matrix3d world_inverse = turn * d.inertia_inverse * turn.transpose();
    int column = before;
    for (int leg = 0; leg < model::kNumLegs; ++leg) {
      const auto l = static_cast<std::size_t>(leg);
      if (!in.contact[step][l]) continue;
      const Eigen::Matrix3d spin = world_inverse * skew(in.foot[step][l] - at.position);  // ω̇ per N
      d.prediction.block<3, 3>(kN * k, column) = 0.5 * dt * dt * turn.transpose() * spin;
      d.prediction.block<3, 3>(kN * k + 3, column) = (0.5 * dt * dt / model.mass) * Eigen::Matrix3d::Identity();
      d.prediction.block<3, 3>(kN * k + 6, column) = dt * spin;
      d.prediction.block<3, 3>(kN * k + 9, column) = (dt / model.mass) * Eigen::Matrix3d::Identity();
      column += 3;
    }
  }
}

// ½ Uᵀ H U + gᵀ U with H = 2 (Pᵀ Q̄ P + W), g = 2 Pᵀ Q̄ (free − reference)
// − 2 W u_share: the forces are drawn towards the share of the horizon's
// weight impulse (m g over every step) that each foot-step in contact would
// carry if all carried alike — not towards zero, which would have the plan
// let the body sag (more so towards the horizon's end, where a force moves
// little), nor towards m g per step, which a gait with flight phases cannot
// give.
void cost(const CentroidalMpcModel& model, const CentroidalMpcInput& in, CentroidalMpcData& d, int unknowns) {
  const int rows = kN * model.steps;
  for (int k = 0; k < model.steps; ++k)
    d.error.segment<kN>(kN * k) = d.free.segment<kN>(kN * k) - pack(in.reference[static_cast<std::size_t>(k)]);
  d.error.head(rows) = d.error.head(rows).cwiseProduct(d.stacked_weight.head(rows));
  for (int c = 0; c < unknowns; ++c)
    d.weighted.col(c).head(rows) = d.prediction.col(c).head(rows).cwiseProduct(d.stacked_weight.head(rows));
  auto hessian = d.hessian.topLeftCorner(unknowns, unknowns);
  hessian.noalias() = d.prediction.topLeftCorner(rows, unknowns).transpose().lazyProduct(
      d.weighted.topLeftCorner(rows, unknowns));
  hessian *= 2.0;
  hessian.diagonal().array() += 2.0 * model.force_weight;
  d.gradient.head(unknowns).noalias() = d.prediction.topLeftCorner(rows, unknowns).transpose() * d.error.head(rows);
  d.gradient.head(unknowns) *= 2.0;
  const double share = model.mass * model::kGravity * model.steps / (unknowns / 3);
  for (int c = 2; c < unknowns; c += 3) d.gradient(c) -= 2.0 * model.force_weight * share;
}

}  // namespace

const CentroidalMpcResult& solveCentroidalMpc(const CentroidalMpcModel& model, const CentroidalMpcInput& in,
                                              CentroidalMpcData& d) {
  CentroidalMpcResult& result = d.result;
  for (Eigen::Vector3d& f : result.force) f.setZero();
  result.unknowns = result.active = 0;
  if (model.steps > d.steps || model.steps < 1) {  // not the model this workspace was sized for
    result.status = QpStatus::TooLarge;
    return result;
  }
  int unknowns = 0;
  for (int k = 0; k < model.steps; ++k) {
    d.first[static_cast<std::size_t>(k)] = unknowns;
    for (bool on : in.contact[static_cast<std::size_t>(k)]) unknowns += on ? 3 : 0;
  }
  d.first[static_cast<std::size_t>(model.steps)] = unknowns;
  result.unknowns = unknowns;
  predict(model, in, d);
  const int rows = kN * model.steps;
  d.predicted.head(rows) = d.free.head(rows);
  if (unknowns == 0) {  // in flight for the whole horizon: nothing to plan
    result.status = QpStatus::Solved;
    return result;
  }
  cost(model, in, d, unknowns);
  const int constraints = kRowsPerForce * unknowns / 3;
  const QpResult r = d.qp->solve(d.hessian.topLeftCorner(unknowns, unknowns), d.gradient.head(unknowns), d.none,
                                 d.nothing, d.pyramids.topLeftCorner(constraints, unknowns),
                                 d.bounds.head(constraints));
  result.status = r.status;
  result.active = r.active;
  if (r.status != QpStatus::Solved) return result;  // no forces: the caller keeps its own
  d.predicted.head(rows).noalias() += d.prediction.topLeftCorner(rows, unknowns) * d.qp->solution();
  plannedForces(in, d, 0, result.force);
  return result;
}

void plannedForces(const CentroidalMpcInput& in, const CentroidalMpcData& d, int step,
                   std::array<Eigen::Vector3d, model::kNumLegs>& force) {
  const auto k = static_cast<std::size_t>(step);
  const bool solved = d.result.status == QpStatus::Solved && d.result.unknowns > 0;
  int column = d.first[k];
  for (std::size_t leg = 0; leg < force.size(); ++leg) {
    const bool planned = solved && in.contact[k][leg];
    force[leg] = planned ? Eigen::Vector3d(d.qp->solution().segment<3>(column)) : Eigen::Vector3d::Zero();
    if (planned) column += 3;
  }
}

}  // namespace leggo::control
