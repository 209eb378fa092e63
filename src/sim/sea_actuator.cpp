#include "leggo/sim/sea_actuator.hpp"
#include "leggo/model/joint_speed_envelope.hpp"
#include "leggo/model/math.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace leggo::sim {

namespace {
TwoMassSeaParams withLimits(const SeaParams& p) {
  TwoMassSeaParams t = p.two_mass;
  t.peak_force = p.peak_force;  // one source: the robot description's actuator
  t.max_linear_speed = p.max_linear_speed;
  return t;
}
}  // namespace

SeaActuator::SeaActuator(const SeaParams& params)
    : p_(params), two_mass_(withLimits(params)), linkage_(params.linkage) {}

double SeaActuator::momentArm(double q) const { return linkage_.momentArm(q); }
double SeaActuator::length(double q) const { return linkage_.length(q); }

void SeaActuator::reset(double q) {
  applied_ = thermal_ = saturation_ = spring_force_ = electrical_power_ = 0.0;
  arm_q_ = 1e9;
  two_mass_.reset(length(q));
}

double SeaActuator::peakTorque(double q) const { return p_.peak_force * momentArm(q); }
double SeaActuator::continuousTorque(double q) const { return p_.continuous_force * momentArm(q); }
double SeaActuator::maxSpeed(double q) const { return model::jointSpeedLimit(p_.max_linear_speed, momentArm(q)); }

double SeaActuator::availableTorque(double q, double qd, double direction) const {
  return availableTorqueWithArm(momentArm(q), qd, direction);
}

double SeaActuator::availableTorqueWithArm(double arm, double qd, double direction) const {
  return model::availableTorque(p_.peak_force, p_.max_linear_speed, arm, qd, direction);
}

double SeaActuator::step(double command, double q, double qd, double dt) {
  if (!std::isfinite(command)) command = 0.0;
  if (dt != last_dt_) {
    // Exact discretisations of the first-order force loop and thermal state over dt.
    loop_alpha_ = model::lowPassGain(p_.bandwidth, dt);
    thermal_alpha_ = model::lowPassGainOfTimeConstant(p_.thermal_time_constant, dt);
    last_dt_ = dt;
  }
  // The arm changes by well under 0.1 % per milliradian: recomputing it only
  // when the joint has moved that far keeps the physics loop cheap.
  if (std::abs(q - arm_q_) > 1e-3) {
    arm_ = momentArm(q);
    arm_q_ = q;
  }
  const double arm = arm_;
  double motor_force = 0.0;
  double positive_work = 0.0, force_squared = 0.0;  // over the step: J, N²·s
  if (p_.model == ActuatorModel::FirstOrder) {
    applied_ = stepFirstOrder(command, arm, qd);
    spring_force_ = motor_force = applied_ / arm;
    positive_work = std::max(0.0, motor_force * arm * qd) * dt;
    force_squared = motor_force * motor_force * dt;
  } else {
    // The drive turns the torque command into a force target with its own
    // model of the linkage (exact here), capped at the peak force.
    const double target = std::clamp(command / arm, -p_.peak_force, p_.peak_force);
    saturation_ = std::max(0.0, std::abs(command) - p_.peak_force * arm);
    spring_force_ = two_mass_.step(target, length(q), arm * qd, dt);
    applied_ = spring_force_ * arm;
    motor_force = two_mass_.motorForce();
    positive_work = two_mass_.positiveWork();
    force_squared = two_mass_.forceSquaredIntegral();
  }
  const double kf = p_.force_constant;
  electrical_power_ = dt > 0.0 && kf > 0.0 ? (positive_work + force_squared * p_.winding_resistance / (kf * kf)) / dt : 0.0;
  // Thermal: dθ/dt = ((F/F_cont)² − θ)/τ, F the actuator force.
  const double load = (motor_force / p_.continuous_force) * (motor_force / p_.continuous_force);
  thermal_ += thermal_alpha_ * (load - thermal_);
  return applied_;
}

double SeaActuator::stepFirstOrder(double command, double arm, double qd) {
  const double limit = availableTorqueWithArm(arm, qd, command >= 0.0 ? 1.0 : -1.0);
  const double target = std::clamp(command, -limit, limit);
  saturation_ = std::abs(command) - std::abs(target);
  return applied_ + loop_alpha_ * (target - applied_);
}

}  // namespace leggo::sim
