#pragma once
// The small maths every layer shares, defined once: π, degrees, angle
// wrapping, the skew-symmetric matrix, the minimum-jerk blend and the gain
// of a sampled first-order low-pass. Header-only; Eigen and <cmath> only.

#include <Eigen/Core>
#include <cmath>
#include <numbers>

namespace leggo::model {

inline constexpr double kPi = std::numbers::pi;

constexpr double degrees(double radians) { return radians * (180.0 / kPi); }
constexpr double radians(double degrees) { return degrees * (kPi / 180.0); }

/// The angle `a` (rad) wrapped to [−π, π].
inline double wrapAngle(double a) { return std::remainder(a, 2.0 * kPi); }

/// [v]×: skew(a) · b = a × b.
inline Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return m;
}

/// The minimum-jerk blend s(u) = 10u³ − 15u⁴ + 6u⁵ from 0 to 1 over u in
/// [0, 1], with zero velocity and acceleration at both ends; its first and
/// second derivatives in u.
constexpr double minimumJerk(double u) { return u * u * u * (10.0 - 15.0 * u + 6.0 * u * u); }
constexpr double minimumJerkRate(double u) { return 30.0 * u * u * (1.0 - u) * (1.0 - u); }
constexpr double minimumJerkAcceleration(double u) { return 60.0 * u * (1.0 - u) * (1.0 - 2.0 * u); }

/// The gain a of y ← y + a (x − y), sampled every `dt` s, for a first-order
/// low-pass of cutoff `cutoff_hz` (a = 1 − e^(−2π f dt)).
inline double lowPassGain(double cutoff_hz, double dt) { return 1.0 - std::exp(-2.0 * kPi * cutoff_hz * dt); }
/// … for a time constant `tau` s (a = 1 − e^(−dt/τ)).
inline double lowPassGainOfTimeConstant(double tau, double dt) { return 1.0 - std::exp(-dt / tau); }

}  // namespace leggo::model
