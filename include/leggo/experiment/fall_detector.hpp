#pragma once
// When a run counts as fallen: the body lower than `height` above the ground
// under it, or its up axis tilted more than `tilt` from vertical. Says when,
// where and by which limit.

#include <optional>
#include <string>

#include "leggo/sim/simulator.hpp"

namespace leggo::experiment {

class FallDetector {
 public:
  FallDetector(double height, double tilt) : height_(height), tilt_(tilt) {}

  /// The fall's description ("the robot fell at t = … s, … m from the start:
  /// …"), or nothing while the robot stands. `travelled`: m from the start.
  std::optional<std::string> check(double t, const sim::GroundTruth& truth, double ground, double travelled) const;

 private:
  double height_, tilt_;
};

}  // namespace leggo::experiment
