#pragma once
// The two-mass series elastic actuator along its own axis: the nut (the
// motor's rotor reflected through the ball screw as a mass m) drives the
// output linkage through the series spring k. The drive closes a force loop
// on the measured spring deflection, faster than the 800 Hz control rate,
// so it is integrated here in sub-steps (plain arithmetic, no MuJoCo).
//
//   m ẍₘ = Fₘ − Fₛ − b_f ẋₘ − F_c tanh(ẋₘ / ε)
//   Fₛ  = k (xₘ − L) + bₛ (ẋₘ − L̇)          L: actuator length at the joint angle
//   Fₘ  = F_d + Kp (F_d − Fₛ) − Kd k (ẋₘ − L̇)  within ±F_peak and the motor's speed envelope
//
// With the output held, the closed loop is m/k F̈ₛ + Kd Ḟₛ + (1 + Kp) Fₛ =
// (1 + Kp) F_d: unit gain, natural frequency ω and damping ζ when
// Kp = (ω²m − k)/k and Kd = 2ζωm/k (the published SEA force-loop form the
// plant profile cites). The derivative acts on the measurement, so a step in
// F_d does not kick the motor.

namespace leggo::sim {

/// From the plant profile's actuator section (the limits from the robot
/// description); nothing here restates a file's value.
struct TwoMassSeaParams {
  double spring_stiffness = 0.0;    ///< N/m, k
  double spring_damping = 0.0;      ///< N·s/m, bₛ
  double reflected_mass = 0.0;      ///< kg, m
  double loop_frequency = 0.0;      ///< Hz, closed force loop's natural frequency
  double loop_damping = 0.0;        ///< ζ of the closed force loop
  double drive_rate = 0.0;          ///< Hz, the drive's force-loop rate (integration sub-steps)
  double coulomb_friction = 0.0;    ///< N, on the nut
  double viscous_friction = 0.0;    ///< N·s/m, on the nut
  double peak_force = 0.0;          ///< N, motor force limit
  double max_linear_speed = 0.0;    ///< m/s, nut speed at which the motor's force reaches zero
};

class TwoMassSea {
 public:
  explicit TwoMassSea(const TwoMassSeaParams& p);

  /// Spring relaxed at actuator length `length`, nut at rest.
  void reset(double length);
  /// Advance by dt towards the spring force `target`, the output at `length`
  /// moving at `length_rate`. Returns the spring force at the end, N.
  double step(double target, double length, double length_rate, double dt);

  double springForce() const { return spring_force_; }  ///< N, what the deflection sensor reads
  double motorForce() const { return motor_force_; }    ///< N, last motor force (after limits)
  double deflection() const { return deflection_; }     ///< m, xₘ − L
  double nutVelocity() const { return v_; }             ///< m/s
  /// J, the motor's positive work on the nut over the last step (Σ max(0, Fₘ ẋₘ) h).
  double positiveWork() const { return positive_work_; }
  /// N²·s, ∫ Fₘ² dt over the last step (the copper loss is it × R / K_f²).
  double forceSquaredIntegral() const { return force_squared_; }
  double kp() const { return kp_; }

 private:
  TwoMassSeaParams p_;
  double kp_ = 0.0, kd_ = 0.0;
  double x_ = 0.0, v_ = 0.0;
  double spring_force_ = 0.0, motor_force_ = 0.0, deflection_ = 0.0;
  double positive_work_ = 0.0, force_squared_ = 0.0;
};

}  // namespace leggo::sim
