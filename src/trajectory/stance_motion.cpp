#include "leggo/trajectory/stance_motion.hpp"

#include <cmath>

namespace leggo::trajectory {

Eigen::Vector3d stanceVelocity(const Twist& twist, const Eigen::Vector3d& r) {
  // ω × r with ω = (0, 0, wz).
  return {-(twist.vx - twist.wz * r.y()), -(twist.vy + twist.wz * r.x()), 0.0};
}

Eigen::Vector3d stanceAcceleration(const Twist& twist, const Twist& twist_rate,
                                   const Eigen::Vector3d& r, const Eigen::Vector3d& rdot) {
  return {-(twist_rate.vx - twist_rate.wz * r.y() - twist.wz * rdot.y()),
          -(twist_rate.vy + twist_rate.wz * r.x() + twist.wz * rdot.x()), 0.0};
}

Eigen::Vector3d flowStance(const Twist& twist, const Eigen::Vector3d& r0, double dt) {
  const double theta = twist.wz * dt;
  // d = ∫0^dt R(ωτ) v dτ = [sinθ/ω, −(1−cosθ)/ω; (1−cosθ)/ω, sinθ/ω] v, with
  // series forms near ω = 0 so a straight walk is exact too.
  double a, b;  // a = sinθ/ω, b = (1 − cosθ)/ω
  if (std::abs(theta) < 1e-6) {
    const double t2 = theta * theta;
    a = dt * (1.0 - t2 / 6.0);
    b = dt * theta * (0.5 - t2 / 24.0);
  } else {
    a = std::sin(theta) / twist.wz;
    b = (1.0 - std::cos(theta)) / twist.wz;
  }
  const double dx = a * twist.vx - b * twist.vy;
  const double dy = b * twist.vx + a * twist.vy;
  const double qx = r0.x() - dx, qy = r0.y() - dy;
  const double c = std::cos(theta), s = std::sin(theta);
  return {c * qx + s * qy, -s * qx + c * qy, r0.z()};
}

TipState stanceState(const Twist& twist, const Eigen::Vector3d& r0, double dt) {
  TipState out;
  out.position = flowStance(twist, r0, dt);
  out.velocity = stanceVelocity(twist, out.position);
  out.acceleration = stanceAcceleration(twist, Twist{}, out.position, out.velocity);
  return out;
}

}  // namespace leggo::trajectory
