#include "leggo/sim/sea_actuator.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace leggo::sim {

SeaActuator::SeaActuator(const SeaParams& params) : p_(params) {
  // The arm is largest where cos θ = b/a; put that at the joint's mid-range.
  phi0_ = std::acos(std::clamp(p_.lever / p_.mount_distance, -1.0, 1.0)) - p_.mid_angle;
}

double SeaActuator::momentArm(double q) const {
  const double a = p_.mount_distance, b = p_.lever, theta = q + phi0_;
  const double length = std::sqrt(a * a + b * b - 2.0 * a * b * std::cos(theta));
  return std::max(1e-6, a * b * std::sin(theta) / length);
}

double SeaActuator::peakTorque(double q) const { return p_.peak_force * momentArm(q); }
double SeaActuator::continuousTorque(double q) const { return p_.continuous_force * momentArm(q); }
double SeaActuator::maxSpeed(double q) const { return p_.max_linear_speed / momentArm(q); }

double SeaActuator::availableTorque(double q, double qd, double direction) const {
  return availableTorqueWithArm(momentArm(q), qd, direction);
}

double SeaActuator::availableTorqueWithArm(double arm, double qd, double direction) const {
  const double peak = p_.peak_force * arm;
  if (direction * qd <= 0.0) return peak;  // braking or at rest: the full force
  const double max_speed = p_.max_linear_speed / arm;
  return peak * std::max(0.0, 1.0 - std::abs(qd) / max_speed);
}

double SeaActuator::step(double command, double q, double qd, double dt) {
  if (!std::isfinite(command)) command = 0.0;
  if (dt != last_dt_) {
    // Exact discretisations of the first-order force loop and thermal state over dt.
    loop_alpha_ = 1.0 - std::exp(-2.0 * std::numbers::pi * p_.bandwidth * dt);
    thermal_alpha_ = 1.0 - std::exp(-dt / p_.thermal_time_constant);
    last_dt_ = dt;
  }
  // The arm changes by well under 0.1 % per milliradian: recomputing it only
  // when the joint has moved that far keeps the physics loop cheap.
  if (std::abs(q - arm_q_) > 1e-3) {
    arm_ = momentArm(q);
    arm_q_ = q;
  }
  const double arm = arm_;
  const double limit = availableTorqueWithArm(arm, qd, command >= 0.0 ? 1.0 : -1.0);
  const double target = std::clamp(command, -limit, limit);
  saturation_ = std::abs(command) - std::abs(target);
  applied_ += loop_alpha_ * (target - applied_);
  // Thermal: dθ/dt = ((F/F_cont)² − θ)/τ, F the actuator force.
  const double force = applied_ / arm;
  const double load = (force / p_.continuous_force) * (force / p_.continuous_force);
  thermal_ += thermal_alpha_ * (load - thermal_);
  return applied_;
}

}  // namespace leggo::sim
