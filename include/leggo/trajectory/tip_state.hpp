#pragma once
#include <Eigen/Core>

namespace leggo::trajectory {

/// A commanded foot-tip state in the body frame (m, m/s, m/s²).
struct TipState {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();
};

/// A planar body twist in the body frame: the paper's velocity command.
struct Twist {
  double vx = 0.0;  ///< m/s forward
  double vy = 0.0;  ///< m/s left
  double wz = 0.0;  ///< rad/s yaw rate, counter-clockwise from above
  bool isZero() const { return vx == 0.0 && vy == 0.0 && wz == 0.0; }
};

/// k times the twist, every component.
inline Twist scaled(const Twist& t, double k) { return {t.vx * k, t.vy * k, t.wz * k}; }

}  // namespace leggo::trajectory
