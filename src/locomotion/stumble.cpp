#include "leggo/locomotion/stumble.hpp"

namespace leggo::locomotion {

double lagAlongSwing(const Eigen::Vector3d& commanded, const Eigen::Vector3d& measured, const Eigen::Vector3d& liftoff,
                     const Eigen::Vector3d& foothold) {
  const Eigen::Vector2d way = (foothold - liftoff).head<2>();
  const double length = way.norm();
  const Eigen::Vector2d behind = (commanded - measured).head<2>();
  if (!(length > 1e-3) || !behind.allFinite()) return 0.0;
  return behind.dot(way) / length;
}

double blockedTime(double held, double lag, double threshold, double dt) { return lag > threshold ? held + dt : 0.0; }

}  // namespace leggo::locomotion
