#include "leggo/experiment/path_score.hpp"

#include <algorithm>
#include <cmath>

namespace leggo::experiment {

void PathScorer::add(double t, const Eigen::Vector2d& xy) {
  if (path_.empty() || t < path_.start) return;
  const double e = std::abs(crossTrack(path_.points, xy));
  sum2_ += e * e;
  max_ = std::max(max_, e);
  ++samples_;
  last_t_ = t;
  last_xy_ = xy;
}

PathScore PathScorer::finish() const {
  PathScore s;
  if (path_.empty()) return s;
  s.scored = true;
  s.length_m = path_.length();
  if (samples_ == 0) return s;
  s.cross_track_rms_m = std::sqrt(sum2_ / static_cast<double>(samples_));
  s.cross_track_max_m = max_;
  const auto& goal = path_.points.back();
  s.goal_error_m = (last_xy_ - Eigen::Vector2d(goal.x, goal.y)).norm();
  s.goal_reached = s.goal_error_m <= path_.goal_tolerance;
  if (s.goal_reached) {
    s.time_to_goal_s = last_t_ - path_.start;
    s.time_ratio = s.time_to_goal_s / (s.length_m / path_.speed);
  }
  return s;
}

}  // namespace leggo::experiment
