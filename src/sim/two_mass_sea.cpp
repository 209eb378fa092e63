#include "leggo/sim/two_mass_sea.hpp"
#include "leggo/model/math.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace leggo::sim {

namespace {
// The width of the Coulomb friction's smooth sign, m/s: a thousandth of the
// nut's top speed, small against any motion that matters.
constexpr double kStictionSpeed = 2.77e-4;
}  // namespace

TwoMassSea::TwoMassSea(const TwoMassSeaParams& p) : p_(p) {
  const double w = 2.0 * model::kPi * p_.loop_frequency;
  kp_ = (w * w * p_.reflected_mass - p_.spring_stiffness) / p_.spring_stiffness;
  kd_ = 2.0 * p_.loop_damping * w * p_.reflected_mass / p_.spring_stiffness;
}

void TwoMassSea::reset(double length) {
  x_ = length;
  v_ = 0.0;
  spring_force_ = motor_force_ = deflection_ = positive_work_ = force_squared_ = 0.0;
}

double TwoMassSea::step(double target, double length, double length_rate, double dt) {
  const int n = std::max(1, static_cast<int>(std::ceil(dt * p_.drive_rate - 1e-9)));
  const double h = dt / n;
  const double k = p_.spring_stiffness, m = p_.reflected_mass;
  positive_work_ = force_squared_ = 0.0;
  // The output moves on at its rate while the physics holds it for dt.
  for (int i = 0; i < n; ++i) {
    const double rel_v = v_ - length_rate;
    const double spring = k * (x_ - (length + i * h * length_rate)) + p_.spring_damping * rel_v;
    double motor = target + kp_ * (target - spring) - kd_ * k * rel_v;
    // The motor's force within its peak, falling linearly to zero at the top
    // speed when it pushes the way the nut moves (braking keeps the peak).
    double limit = p_.peak_force;
    if (motor * v_ > 0.0) limit *= std::max(0.0, 1.0 - std::abs(v_) / p_.max_linear_speed);
    motor = std::clamp(motor, -limit, limit);
    const double friction = p_.coulomb_friction * std::tanh(v_ / kStictionSpeed) + p_.viscous_friction * v_;
    // Semi-implicit Euler: stable for the spring–mass at h·ω ≪ 1.
    const double v_before = v_;
    v_ += h * (motor - spring - friction) / m;
    x_ += h * v_;
    motor_force_ = motor;
    positive_work_ += std::max(0.0, motor * 0.5 * (v_before + v_)) * h;
    force_squared_ += motor * motor * h;
  }
  deflection_ = x_ - (length + dt * length_rate);
  spring_force_ = k * deflection_ + p_.spring_damping * (v_ - length_rate);
  return spring_force_;
}

}  // namespace leggo::sim
