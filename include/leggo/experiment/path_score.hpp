#pragma once
// How a run walked a scenario's path (scenario_path.hpp), from MuJoCo's
// body position: the cross-track error against the path's polyline while
// the robot was on its way, and whether and when it reached the goal. The
// robot's own view of the path (the follower's, on the state estimate) is
// not used: it drifts with the estimate, and the score should see that.

#include <Eigen/Core>

#include "leggo/experiment/scenario_path.hpp"

namespace leggo::experiment {

struct PathScore {
  bool scored = false;            ///< the scenario gave a path
  double length_m = 0.0;          ///< the path's
  double cross_track_rms_m = 0.0, cross_track_max_m = 0.0;  ///< from the start to the end of the run
  double goal_error_m = 0.0;      ///< the body's distance to the last point at the end
  bool goal_reached = false;      ///< within the path's goal tolerance at the end
  double time_to_goal_s = 0.0;    ///< from the path's start to the end (when reached)
  /// time_to_goal over the path's length at its speed (when reached): 1 walks it
  /// at the speed asked throughout; the ramps and the slowing at turns add.
  double time_ratio = 0.0;
};

class PathScorer {
 public:
  PathScorer() = default;
  explicit PathScorer(ScenarioPath path) : path_(std::move(path)) {}
  /// One tick: the time, s, and the body's world xy, m.
  void add(double t, const Eigen::Vector2d& xy);
  PathScore finish() const;

 private:
  ScenarioPath path_;
  double sum2_ = 0.0, max_ = 0.0, last_t_ = 0.0;
  long samples_ = 0;
  Eigen::Vector2d last_xy_ = Eigen::Vector2d::Zero();
};

}  // namespace leggo::experiment
