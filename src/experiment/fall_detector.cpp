#include "leggo/experiment/fall_detector.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace leggo::experiment {

std::optional<std::string> FallDetector::check(double t, const sim::GroundTruth& truth, double ground,
                                               double travelled) const {
  const double clearance = truth.position.z() - ground;
  const Eigen::Vector3d up = truth.orientation * Eigen::Vector3d::UnitZ();
  const double tilt = std::acos(std::clamp(up.z(), -1.0, 1.0));
  if (clearance >= height_ && tilt <= tilt_) return std::nullopt;
  std::ostringstream msg;
  msg.precision(3);
  msg << "the robot fell at t = " << t << " s, " << travelled << " m from the start: ";
  if (clearance < height_) {
    msg << "body " << clearance << " m above the ground (limit " << height_ << " m)";
  } else {
    msg << "body tilted " << tilt << " rad (limit " << tilt_ << " rad)";
  }
  return msg.str();
}

}  // namespace leggo::experiment
