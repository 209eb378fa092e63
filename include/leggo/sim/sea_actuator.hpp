#pragma once
// Series elastic actuator model of one joint, between the controller's torque
// command and the physics (no MuJoCo here: plain, testable arithmetic).
//
// Linkage: model/actuator_linkage.hpp (the moment arm, and with it the
// available torque and speed, vary with the joint angle).
//
// Two force paths (the plant profile chooses):
// - first order (the ideal plant): the command is saturated at the available
//   torque — peak force times the arm, reduced linearly to zero at the speed
//   limit v_max/r when the joint moves in the direction of the torque (a
//   torque–speed envelope; braking keeps the full peak) — and tracked by a
//   first-order force loop of the given bandwidth;
// - two mass (the realistic plant): the command becomes a spring-force target
//   for the drive's own force loop through the series spring (two_mass_sea.hpp);
//   the envelope then acts on the motor, and the joint feels spring force × arm.
// A first-order thermal state, whose steady state at the continuous force is
// 1, tracks continuous overload (of the motor's force).

#include "leggo/model/actuator_linkage.hpp"
#include "leggo/sim/plant_profile.hpp"
#include "leggo/sim/two_mass_sea.hpp"

namespace leggo::sim {

/// From the robot description (seaParams()) and the plant profile; nothing
/// here restates a file's value.
struct SeaParams {
  double peak_force = 0.0;           ///< N
  double continuous_force = 0.0;     ///< N
  double max_linear_speed = 0.0;     ///< m/s
  double bandwidth = 0.0;            ///< Hz
  model::ActuatorLinkage linkage;    ///< the joint's linkage (model/actuator_linkage.hpp)
  double thermal_time_constant = 0.0;  ///< s
  double force_constant = 0.0;       ///< N/A
  double winding_resistance = 0.0;   ///< Ω
  ActuatorModel model = ActuatorModel::FirstOrder;
  TwoMassSeaParams two_mass;  ///< when model is TwoMass (its force and speed limits are set from the above)
};

class SeaActuator {
 public:
  explicit SeaActuator(const SeaParams& params);

  double momentArm(double q) const;        ///< m
  double length(double q) const;           ///< m, actuator length L(q); dL/dq = momentArm(q)
  double peakTorque(double q) const;       ///< N·m, peak force × arm
  double continuousTorque(double q) const; ///< N·m
  double maxSpeed(double q) const;         ///< rad/s, linear speed / arm
  /// Largest torque of the sign of `direction` the actuator can give at (q, q̇).
  double availableTorque(double q, double qd, double direction) const;

  /// Advance by dt with the commanded torque; returns the torque applied.
  double step(double command, double q, double qd, double dt);

  double applied() const { return applied_; }  ///< N·m, on the joint (spring force × arm when two-mass)
  double springForce() const { return spring_force_; }  ///< N, the force along the actuator
  double deflection() const { return two_mass_.deflection(); }  ///< m, spring deflection (two-mass; 0 otherwise)
  double thermalLoad() const { return thermal_; }  ///< 1 = at the continuous rating's steady state
  double saturation() const { return saturation_; }  ///< |command| − available when clipped, else 0
  /// W drawn from the bus over the last step, on average: the motor's
  /// positive mechanical work (the nut's friction included, nothing
  /// regenerated) plus the copper loss (F/K_f)² R of its current.
  double electricalPower() const { return electrical_power_; }
  /// At rest at joint angle q, no force, the spring relaxed.
  void reset(double q);

 private:
  double availableTorqueWithArm(double arm, double qd, double direction) const;

  double stepFirstOrder(double command, double arm, double qd);

  SeaParams p_;
  TwoMassSea two_mass_;
  model::ActuatorLinkage linkage_;
  double arm_q_ = 1e9;     // the angle the cached arm was computed at
  double arm_ = 0.0;
  double last_dt_ = -1.0;  // the loop and thermal factors below are for this step
  double loop_alpha_ = 0.0;
  double thermal_alpha_ = 0.0;
  double applied_ = 0.0;
  double thermal_ = 0.0;
  double saturation_ = 0.0;
  double spring_force_ = 0.0;
  double electrical_power_ = 0.0;
};

}  // namespace leggo::sim
