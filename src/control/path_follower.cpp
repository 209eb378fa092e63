#include "leggo/control/path_follower.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "leggo/model/heading.hpp"
#include "leggo/model/math.hpp"
#include "leggo/model/polyline.hpp"

namespace leggo::control {
namespace {

using Vec2 = Eigen::Vector2d;

Vec2 at(const PathFollowerData& d, std::size_t i) { return {d.points[i].x, d.points[i].y}; }

// The segment (i to i + 1) that arc length s lies on, sought forwards from `from`.
std::size_t segmentAt(const PathFollowerData& d, double s, std::size_t from) {
  std::size_t i = std::min(from, d.points.size() - 2);
  while (i + 2 < d.points.size() && d.arc[i + 1] < s) ++i;
  return i;
}

double tangent(const PathFollowerData& d, std::size_t i) {
  const Vec2 dir = at(d, i + 1) - at(d, i);
  return std::atan2(dir.y(), dir.x());
}

// Share of segment i at arc length s, in [0, 1].
double shareOf(const PathFollowerData& d, std::size_t i, double s) {
  return std::clamp((s - d.arc[i]) / (d.arc[i + 1] - d.arc[i]), 0.0, 1.0);
}

Vec2 pointAt(const PathFollowerData& d, std::size_t i, double s) {
  return at(d, i) + shareOf(d, i, s) * (at(d, i + 1) - at(d, i));
}

// The body's heading wanted at arc length s on segment i: the segment's
// tangent, or the waypoints' headings interpolated where they give them.
double headingAt(const PathFollowerData& d, std::size_t i, double s) {
  const double t = tangent(d, i);
  const Waypoint &a = d.points[i], &b = d.points[i + 1];
  const double h0 = a.has_heading ? a.heading : t;
  const double h1 = b.has_heading ? b.heading : t;
  return model::wrapAngle(h0 + shareOf(d, i, s) * model::wrapAngle(h1 - h0));
}

// Moves data.segment and data.along to the body's nearest point, sought
// forwards from the last one within two lookaheads, and sets the cross-track error.
void findNearest(const PathFollowerParams& p, PathFollowerData& d, const Vec2& xy) {
  double best = std::numeric_limits<double>::infinity();
  const double window = d.along + 2.0 * p.lookahead;
  for (std::size_t i = d.segment; i + 1 < d.points.size() && d.arc[i] <= window; ++i) {
    const model::SegmentProjection near = model::projectOnSegment(at(d, i), at(d, i + 1), xy);
    if (near.offset.norm() < best) {
      best = near.offset.norm();
      d.segment = i;
      d.along = d.arc[i] + near.share * (d.arc[i + 1] - d.arc[i]);
      const Vec2 u = (at(d, i + 1) - at(d, i)).normalized();
      d.cross_track = u.x() * near.offset.y() - u.y() * near.offset.x();
    }
  }
}

// m of path beyond the body's nearest point.
double remaining(const PathFollowerData& d) { return d.arc.back() - d.along; }

// The world velocity's speed: the path's, slowed where it turns within the
// lookahead and before the goal.
double speedAt(const PathFollowerParams& p, const PathFollowerData& d, std::size_t carrot_segment, double goal_distance) {
  double v = d.speed;
  const double turn = std::abs(model::wrapAngle(tangent(d, carrot_segment) - tangent(d, d.segment)));
  const double curvature = turn / p.lookahead;
  if (curvature > 0.0) {
    v = std::min({v, std::sqrt(p.max_lateral_acceleration / curvature), p.max_yaw_rate / curvature});
  }
  return std::min(v, std::sqrt(2.0 * p.goal_deceleration * std::max(remaining(d), goal_distance)));
}

double yawRate(const PathFollowerParams& p, PathFollowerData& d, double target, double heading) {
  d.heading_error = model::wrapAngle(target - heading);
  return std::clamp(p.heading_gain * d.heading_error, -p.max_yaw_rate, p.max_yaw_rate);
}

trajectory::Twist update(const PathFollowerParams& p, PathFollowerData& d, const BodyEstimate& e) {
  const Vec2 xy = e.position.head<2>();
  const double heading = model::headingOf(e.orientation);
  findNearest(p, d, xy);
  const Waypoint& goal = d.points.back();
  const double goal_distance = (xy - Vec2(goal.x, goal.y)).norm();
  // At the goal (and not at a point of a path that comes back past it):
  // within the tolerance and no longer closing in (the slowing brings the
  // body onto the point, not to the tolerance's edge), or on the point.
  const bool closing = goal_distance < d.goal_distance - PathFollowerData::kMinSpacing;
  if (goal_distance <= d.goal_tolerance && remaining(d) <= d.goal_tolerance + p.lookahead &&
      (!closing || goal_distance <= PathFollowerData::kOnGoal)) {
    d.at_goal = true;
  }
  d.goal_distance = goal_distance;
  // There: turn to its heading, if it gives one, then stop.
  if (d.at_goal) {
    const double wz = goal.has_heading ? yawRate(p, d, goal.heading, heading) : 0.0;
    if (!goal.has_heading || std::abs(d.heading_error) <= p.heading_tolerance) {
      d.active = false;
      d.arrived = true;
      return {};
    }
    return {0.0, 0.0, wz};
  }
  const double carrot_s = std::min(d.along + p.lookahead, d.arc.back());
  const std::size_t k = segmentAt(d, carrot_s, d.segment);
  Vec2 towards = pointAt(d, k, carrot_s) - xy;
  if (towards.norm() < 1e-9) towards = at(d, k + 1) - at(d, k);
  const Vec2 world = speedAt(p, d, k, goal_distance) * towards.normalized();
  const double c = std::cos(heading), s = std::sin(heading);
  return {c * world.x() + s * world.y(), -s * world.x() + c * world.y(), yawRate(p, d, headingAt(d, k, carrot_s), heading)};
}

}  // namespace

const char* describe(PathError error) {
  switch (error) {
    case PathError::None: return "";
    case PathError::TooFewPoints: return "a path needs at least 2 points";
    case PathError::TooManyPoints: return "a path has at most 4096 points";
    case PathError::NotFinite: return "a point or heading is not a finite number";
    case PathError::RepeatedPoint: return "two consecutive points are the same (within 1 mm)";
    case PathError::HeadingOutOfRange: return "a heading is outside [-pi, pi] rad";
    case PathError::BadSpeed: return "the speed must be positive and finite";
    case PathError::BadTolerance: return "the goal tolerance must be positive and finite";
  }
  return "";
}

PathFollowerData::PathFollowerData() {
  points.reserve(kCapacity);
  arc.reserve(kCapacity);
}

PathError setPath(PathFollowerData& d, std::span<const Waypoint> points, double speed, double goal_tolerance) {
  if (points.size() < 2) return PathError::TooFewPoints;
  if (points.size() > PathFollowerData::kCapacity) return PathError::TooManyPoints;
  if (!(std::isfinite(speed) && speed > 0.0)) return PathError::BadSpeed;
  if (!(std::isfinite(goal_tolerance) && goal_tolerance > 0.0)) return PathError::BadTolerance;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Waypoint& w = points[i];
    if (!std::isfinite(w.x) || !std::isfinite(w.y) || (w.has_heading && !std::isfinite(w.heading))) {
      return PathError::NotFinite;
    }
    if (w.has_heading && std::abs(w.heading) > std::numbers::pi) return PathError::HeadingOutOfRange;
    if (i > 0 && std::hypot(w.x - points[i - 1].x, w.y - points[i - 1].y) < PathFollowerData::kMinSpacing) {
      return PathError::RepeatedPoint;
    }
  }
  d.points.assign(points.begin(), points.end());  // within the reserved capacity
  d.arc.resize(points.size());
  d.arc[0] = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) d.arc[i] = d.arc[i - 1] + (at(d, i) - at(d, i - 1)).norm();
  d.speed = speed;
  d.goal_tolerance = goal_tolerance;
  d.active = true;
  d.arrived = false;
  d.segment = 0;
  d.along = d.cross_track = d.heading_error = 0.0;
  d.goal_distance = std::numeric_limits<double>::infinity();
  d.at_goal = false;
  d.twist = {};
  d.since_update = std::numeric_limits<double>::infinity();  // the first update at once
  return PathError::None;
}

void clearPath(PathFollowerData& d) {
  d.active = false;
  d.twist = {};
}

trajectory::Twist followPath(const PathFollowerParams& p, PathFollowerData& d, const BodyEstimate& e, double dt) {
  if (!d.active || !e.valid) return {};
  d.since_update += dt;
  if (d.since_update >= p.update_interval) {
    d.since_update = 0.0;
    d.twist = update(p, d, e);
  }
  return d.twist;
}

}  // namespace leggo::control
