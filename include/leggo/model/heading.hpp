#pragma once
// A body's heading: the yaw of its ZYX angles, the direction of its x axis
// in the world's horizontal plane (rad, (−π, π]). One definition for the
// controller, the logs and the metrics.

#include <Eigen/Geometry>
#include <cmath>

namespace leggo::model {

inline double headingOf(const Eigen::Quaterniond& q) {
  return std::atan2(2.0 * (q.w() * q.z() + q.x() * q.y()), 1.0 - 2.0 * (q.y() * q.y() + q.z() * q.z()));
}

}  // namespace leggo::model
