#pragma once
// The linear actuator's linkage of one joint: what the robot's geometry says
// about the torque its drive can give (core layer: the simulator's actuator
// and the controller's leg-health monitor share it).
//
// A linear actuator of length L(θ) = √(a² + b² − 2ab cos θ) between a fixed
// point at distance a from the joint and a lever of length b turns force
// into torque with the moment arm r(θ) = ab sin θ / L(θ), θ = q + φ0. The
// arm peaks at b when the actuator is perpendicular to the lever
// (cos θ = b/a); b is the arm that turns the peak force into the joint's
// rated peak torque and φ0 puts that optimum at mid-range, so available
// torque F·r and speed v/r both vary with angle, the torque falling towards
// the joint limits (paper, "Actuator Selection"). Available torque: peak
// force times the arm, reduced linearly to zero at the speed limit v_max/r
// when the joint moves in the direction of the torque (braking keeps the
// full peak).

#include "leggo/model/robot_model.hpp"

namespace leggo::model {

class ActuatorLinkage {
 public:
  ActuatorLinkage() = default;
  /// a: joint axis to the actuator's fixed end, b: the lever, m; the arm is
  /// largest (= b) at mid_angle, rad.
  ActuatorLinkage(double mount_distance, double lever, double mid_angle);
  /// Joint k (0 coxa, 1 femur, 2 tibia) of `leg` as the robot file gives it.
  static ActuatorLinkage of(const RobotModel& robot, int leg, int k);

  double momentArm(double q) const;  ///< m
  double length(double q) const;     ///< m, L(q); dL/dq = momentArm(q)

 private:
  double a_ = 1.0, b_ = 0.0, phi0_ = 0.0;
};

/// N·m: the largest torque of the sign of `direction` a drive of peak force
/// `peak_force` (N) and top speed `max_speed` (m/s) gives through a moment
/// arm `arm` (m) at joint speed qd (rad/s).
double availableTorque(double peak_force, double max_speed, double arm, double qd, double direction);

}  // namespace leggo::model
