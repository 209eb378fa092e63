#pragma once
// Quartic and quintic Bézier curves in 3-D, evaluated with their first and
// second derivatives with respect to the curve parameter w ∈ [0, 1].
// Header-only and allocation-free: it runs in the control tick.

#include <Eigen/Core>
#include <array>

namespace leggo::trajectory {

struct QuarticBezier {
  std::array<Eigen::Vector3d, 5> p;

  /// B(w) = Σ C(4,i) (1−w)^(4−i) w^i P_i.
  Eigen::Vector3d position(double w) const {
    const double u = 1.0 - w;
    return u * u * u * u * p[0] + 4.0 * u * u * u * w * p[1] + 6.0 * u * u * w * w * p[2] +
           4.0 * u * w * w * w * p[3] + w * w * w * w * p[4];
  }
  /// B'(w): a cubic on the differences 4 (P_{i+1} − P_i).
  Eigen::Vector3d derivative(double w) const {
    const double u = 1.0 - w;
    return 4.0 * (u * u * u * (p[1] - p[0]) + 3.0 * u * u * w * (p[2] - p[1]) +
                  3.0 * u * w * w * (p[3] - p[2]) + w * w * w * (p[4] - p[3]));
  }
  /// B''(w): a quadratic on the second differences 12 (P_{i+2} − 2 P_{i+1} + P_i).
  Eigen::Vector3d secondDerivative(double w) const {
    const double u = 1.0 - w;
    return 12.0 * (u * u * (p[2] - 2.0 * p[1] + p[0]) + 2.0 * u * w * (p[3] - 2.0 * p[2] + p[1]) +
                   w * w * (p[4] - 2.0 * p[3] + p[2]));
  }
};

/// Six control points: enough to meet position, velocity and acceleration
/// at both ends.
struct QuinticBezier {
  std::array<Eigen::Vector3d, 6> p;

  /// B(w) = Σ C(5,i) (1−w)^(5−i) w^i P_i.
  Eigen::Vector3d position(double w) const {
    const double u = 1.0 - w;
    return u * u * u * u * u * p[0] + 5.0 * u * u * u * u * w * p[1] + 10.0 * u * u * u * w * w * p[2] +
           10.0 * u * u * w * w * w * p[3] + 5.0 * u * w * w * w * w * p[4] + w * w * w * w * w * p[5];
  }
  /// B'(w): a quartic on the differences 5 (P_{i+1} − P_i).
  Eigen::Vector3d derivative(double w) const {
    const double u = 1.0 - w;
    return 5.0 * (u * u * u * u * (p[1] - p[0]) + 4.0 * u * u * u * w * (p[2] - p[1]) +
                  6.0 * u * u * w * w * (p[3] - p[2]) + 4.0 * u * w * w * w * (p[4] - p[3]) +
                  w * w * w * w * (p[5] - p[4]));
  }
  /// B''(w): a cubic on the second differences 20 (P_{i+2} − 2 P_{i+1} + P_i).
  Eigen::Vector3d secondDerivative(double w) const {
    const double u = 1.0 - w;
    return 20.0 * (u * u * u * (p[2] - 2.0 * p[1] + p[0]) + 3.0 * u * u * w * (p[3] - 2.0 * p[2] + p[1]) +
                   3.0 * u * w * w * (p[4] - 2.0 * p[3] + p[2]) + w * w * w * (p[5] - 2.0 * p[4] + p[3]));
  }
};

}  // namespace leggo::trajectory
