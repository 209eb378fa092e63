#pragma once
// A scenario's path (its `path` key, instead of a `command`): waypoints in
// the world frame that the controller's path follower walks
// (control/path_follower.hpp), and how a run is scored against it.

#include <Eigen/Core>
#include <span>
#include <vector>

#include "leggo/config/yaml_section.hpp"
#include "leggo/control/path_follower.hpp"

namespace YAML {
class Emitter;
}

namespace leggo::experiment {

struct ScenarioPath {
  std::vector<control::Waypoint> points;  ///< world frame; headings in rad
  double speed = 0.0;                     ///< m/s along it
  double goal_tolerance = 0.0;            ///< m, arrived within this of the last point
  double start = 0.0;                     ///< s, when the robot sets off (it stands before)
  bool empty() const { return points.empty(); }
  double length() const;                  ///< m
};

/// `path`: {speed, goal_tolerance, start, points: [{x, y, heading}]}, heading in
/// degrees. ConfigError (file, line, key) for fewer than 2 or more than
/// PathFollowerData::kCapacity points, a point that repeats the one before,
/// a heading outside [-180, 180] deg, or a value that is not a number.
ScenarioPath readScenarioPath(config::Section& root);
/// The same back as YAML (headings in degrees), for the resolved scenario.
void emitScenarioPath(YAML::Emitter& y, const ScenarioPath& path);

/// The body's distance from the path's polyline, m, signed: positive to the
/// left of its way. Searches every segment (a metric, not the tick).
double crossTrack(std::span<const control::Waypoint> path, const Eigen::Vector2d& xy);

}  // namespace leggo::experiment
