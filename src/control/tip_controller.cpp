#include "leggo/control/tip_controller.hpp"

#include <algorithm>
#include <cmath>

namespace leggo::control {

TipController::TipController(const model::RobotModel& robot, const TipControllerParams& params)
    : robot_(robot), params_(params) {
  // The paper's controller has no body-attitude feedback: gravity is taken
  // along the body's −z, as for a level body.
  const Eigen::Vector3d gravity(0.0, 0.0, -model::kGravity);
  for (std::size_t i = 0; i < dynamics_.size(); ++i)
    dynamics_[i] = LegDynamics(robot.legs[i], gravity);
}

model::JointVector TipController::impedanceTorque(const model::LegModel& leg, const model::JointVector& q,
                                                  const model::JointVector& qd,
                                                  const trajectory::TipState& desired,
                                                  const ImpedanceParams& gains, Eigen::Vector3d* force) {
  return impedanceTorque(model::tipJacobian(leg, q), model::tipPosition(leg, q), qd, desired, gains, force);
}

model::JointVector TipController::impedanceTorque(const Eigen::Matrix3d& j, const Eigen::Vector3d& x,
                                                  const model::JointVector& qd,
                                                  const trajectory::TipState& desired,
                                                  const ImpedanceParams& gains, Eigen::Vector3d* force) {
  const Eigen::Vector3d xd = j * qd;
  const Eigen::Vector3d f = gains.kp.cwiseProduct(desired.position - x) + gains.kv.cwiseProduct(desired.velocity - xd);
  if (force != nullptr) *force = f;
  return j.transpose() * f;
}

double TipController::stanceWeight(const LegCommandInput& c) const {
  // Without contact sensing the gait signal says which feet carry load. With
  // a load transition the share ramps in over the first part of stance and
  // out over the last, so the force at a foot does not step.
  if (c.signal != gait::Signal::Stance) return 0.0;
  const double ramp = params_.load_transition;
  if (ramp <= 0.0) return 1.0;
  const double edge = std::min(c.progress, 1.0 - c.progress) / ramp;
  return std::clamp(edge, 0.02, 1.0);
}

void TipController::tick(const std::array<LegCommandInput, model::kNumLegs>& commands,
                         const MeasuredLegs& legs, const std::array<model::JointVector, model::kNumLegs>& qd,
                         const Eigen::Vector3d& body_acceleration, double load_share,
                         const BodyWrench& feedback) {
  // Measured tips first: the stance solve needs all of them.
  StanceForceInput solver_input;
  for (std::size_t i = 0; i < legs_.size(); ++i) {
    legs_[i].tip = legs[i].tip;
    legs_[i].tip_velocity = legs[i].jacobian * qd[i];
    solver_input.foot[i] = legs_[i].tip;
    solver_input.weight[i] = params_.stance_forces ? stanceWeight(commands[i]) : 0.0;
  }
  solver_input.com = robot_.body.com;
  solver_input.mass = (robot_.totalMass() + params_.payload) * load_share;
  solver_input.acceleration = body_acceleration;
  solver_input.gravity = feedback.gravity;
  solver_input.force = load_share * feedback.force;
  solver_input.moment = load_share * feedback.moment;
  stance_ = solveStanceForces(solver_input, params_.solver);

  for (std::size_t i = 0; i < legs_.size(); ++i) {
    const auto& leg = robot_.legs[i];
    auto& out = legs_[i];
    const auto& desired = commands[i].desired;

    const model::IkResult ik = model::inverseKinematics(leg, desired.position);
    out.ik = ik.status;
    out.q_des = ik.q;
    // q̇ = J⁻¹ ẋ, then q̈ = J⁻¹ (ẍ − J̇ q̇).
    const model::LegTrig trig(out.q_des);
    const Eigen::Matrix3d j_des = model::tipJacobian(leg, trig);
    model::jointVelocities(j_des, desired.velocity, out.qd_des);
    const Eigen::Vector3d bias = model::tipJacobianRateTimesQd(leg, trig, out.qd_des);
    model::jointVelocities(j_des, desired.acceleration - bias, out.qdd_des);

    if (params_.inverse_dynamics) {
      dynamics_[i].torques(out.q_des, out.qd_des, out.qdd_des, out.tau_id);
    } else {
      out.tau_id.setZero();
    }
    out.tau_impedance = impedanceTorque(legs[i].jacobian, out.tip, qd[i], desired, params_.impedance, &out.impedance_force);
    out.tau_stance = -(legs[i].jacobian.transpose() * stance_.force[i]);

    out.saturated = 0;
    const model::JointVector total = out.tau_impedance + out.tau_id + out.tau_stance;
    for (int k = 0; k < model::kJointsPerLeg; ++k) {
      const double peak = leg.joints[static_cast<std::size_t>(k)].peak_torque;
      const double t = std::isfinite(total[k]) ? total[k] : 0.0;
      out.tau[k] = std::clamp(t, -peak, peak);
      if (std::abs(t) > peak) ++out.saturated;
    }
  }
}

}  // namespace leggo::control
