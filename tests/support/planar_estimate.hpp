#pragma once
// A state estimate of a body standing at (x, y) with a heading, at Bruce's
// stance height: what the track hold, the path follower and the map
// localizer are handed in their tests.
#include <Eigen/Geometry>

#include "leggo/control/state_estimator.hpp"

namespace leggo::test {

inline control::BodyEstimate planarEstimate(double x, double y, double heading) {
  control::BodyEstimate e;
  e.position = Eigen::Vector3d(x, y, 0.39);
  e.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(heading, Eigen::Vector3d::UnitZ()));
  e.valid = true;
  return e;
}

}  // namespace leggo::test
