#pragma once
// A SLAM's geometry_msgs/PoseWithCovarianceStamped, as the controller's pose
// correction (control/map_localizer.hpp): the stamp on the clock the robot
// stamps its own odometry with (leggo serve: the plant's, published on
// rt/clock), the position's x and y, the heading of the orientation, and the
// (x, y, yaw) block of the 6 × 6 covariance. An orientation that is not a
// unit quaternion (within 1 %) gives a heading that is not a number, so the
// correction is refused as not finite; everything else is judged by the
// controller. No allocation.

#include <Eigen/Geometry>
#include <cmath>
#include <limits>

#include "leggo/control/map_localizer.hpp"
#include "leggo/model/heading.hpp"
#include "leggo/ros/ros_messages.hpp"

namespace leggo::runtime {

/// The heading of a unit quaternion (within 1 %); NaN for anything else.
inline double headingOfUnit(const ros::Quaternion& o) {
  const Eigen::Quaterniond q(o.w, o.x, o.y, o.z);
  const double norm = q.norm();
  return std::isfinite(norm) && std::abs(norm - 1.0) <= 0.01 ? model::headingOf(q.normalized())
                                                             : std::numeric_limits<double>::quiet_NaN();
}

inline control::PoseCorrection poseCorrectionFrom(const ros::PoseWithCovarianceStamped& m) {
  control::PoseCorrection c;
  c.stamp = static_cast<double>(m.header.stamp.sec) + 1e-9 * static_cast<double>(m.header.stamp.nanosec);
  c.x = m.position.x;
  c.y = m.position.y;
  c.yaw = headingOfUnit(m.orientation);
  constexpr int kIndex[3] = {0, 1, 5};  // x, y and rotation about z in the 6 × 6
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) c.covariance(i, j) = m.covariance[static_cast<std::size_t>(6 * kIndex[i] + kIndex[j])];
  return c;
}

}  // namespace leggo::runtime
