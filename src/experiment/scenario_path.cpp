#include "leggo/experiment/scenario_path.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <limits>
#include <string>

#include "leggo/model/math.hpp"
#include "leggo/model/polyline.hpp"

namespace leggo::experiment {

double ScenarioPath::length() const {
  double total = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) {
    total += std::hypot(points[i].x - points[i - 1].x, points[i].y - points[i - 1].y);
  }
  return total;
}

ScenarioPath readScenarioPath(config::Section& root) {
  config::Section s = root.section("path", "waypoints to walk, world frame, instead of a command");
  ScenarioPath path;
  path.speed = s.number("speed", {0.01, 5.0}, "m/s", "speed along the path");
  path.goal_tolerance = s.numberOr("goal_tolerance", 0.2, {0.01, 5.0}, "m", "arrived within this of the last point");
  path.start = s.numberOr("start", 0.0, config::nonNegative(1e5), "s", "when the robot sets off");
  const auto items = s.list("points", "waypoints: [{x, y, heading}], world frame");
  if (items.size() < 2) s.fail("points", "a path needs at least 2 points");
  if (items.size() > control::PathFollowerData::kCapacity) {
    s.fail("points", "a path has at most " + std::to_string(control::PathFollowerData::kCapacity) + " points");
  }
  for (const auto& item : items) {
    config::Section p = item;
    control::Waypoint w;
    w.x = p.number("x", {-1e4, 1e4}, "m", "world x");
    w.y = p.number("y", {-1e4, 1e4}, "m", "world y");
    if (p.has("heading")) {
      w.heading = model::radians(p.number("heading", {-180.0, 180.0}, "deg", "the body's heading there"));
      w.has_heading = true;
    }
    if (!path.points.empty() &&
        std::hypot(w.x - path.points.back().x, w.y - path.points.back().y) < control::PathFollowerData::kMinSpacing) {
      p.fail("x", "repeats the point before it (closer than 1 mm)");
    }
    p.finish();
    path.points.push_back(w);
  }
  s.finish();
  return path;
}

void emitScenarioPath(YAML::Emitter& y, const ScenarioPath& path) {
  y << YAML::Key << "path" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "speed" << YAML::Value << path.speed << YAML::Key << "goal_tolerance" << YAML::Value
    << path.goal_tolerance << YAML::Key << "start" << YAML::Value << path.start;
  y << YAML::Key << "points" << YAML::Value << YAML::BeginSeq;
  for (const auto& w : path.points) {
    y << YAML::Flow << YAML::BeginMap << YAML::Key << "x" << YAML::Value << w.x << YAML::Key << "y" << YAML::Value << w.y;
    if (w.has_heading) y << YAML::Key << "heading" << YAML::Value << model::degrees(w.heading);
    y << YAML::EndMap;
  }
  y << YAML::EndSeq << YAML::EndMap;
}

double crossTrack(std::span<const control::Waypoint> path, const Eigen::Vector2d& xy) {
  double best = std::numeric_limits<double>::infinity(), signed_best = 0.0;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const Eigen::Vector2d a(path[i].x, path[i].y), b(path[i + 1].x, path[i + 1].y), ab = b - a;
    const Eigen::Vector2d off = model::projectOnSegment(a, b, xy).offset;
    if (off.norm() < best) {
      best = off.norm();
      signed_best = (ab.x() * off.y() - ab.y() * off.x()) >= 0.0 ? best : -best;
    }
  }
  return signed_best;
}

}  // namespace leggo::experiment
