#pragma once
// Path following: turns a path (waypoints in the odometry frame, optional
// headings) into the twist the controller walks, against the state
// estimate. Bruce walks sideways as well as forwards, so the follower
// steers the way a holonomic base is steered ("carrot" pursuit, the
// holonomic form of pure pursuit):
//
//   carrot     the path's point one lookahead L further along the path than
//              the body's nearest point (the path's end, near the goal);
//   velocity   towards the carrot, in the world, at the path's speed,
//              slowed where the path turns (|κ| v² ≤ a_lat and |κ| v ≤
//              ω_max, κ the turn of the path's tangent over the lookahead
//              divided by L) and before the goal (v² ≤ 2 a_goal s_left);
//   heading    the path's tangent at the carrot, or where waypoints give
//              headings the heading interpolated along the segment; a
//              proportional yaw rate towards it, clamped to ± ω_max;
//   arrival    the body within the path's goal tolerance of the last point
//              and no longer closing in on it (or within kOnGoal of it), and
//              within heading_tolerance of its heading when it gives one
//              (turning in place to it first): the follower stops and says
//              so. Stopping at the tolerance's edge instead leaves any
//              error of the estimate beyond it (docs/design/paths.md).
//
// Pointing the velocity at the carrot closes the loop on the cross-track
// error without a gain of its own: an offset e turns the velocity by
// atan(e / L) towards the path, and the offset decays over about L of
// travel. The twist is recomputed every update_interval and held between,
// as the track hold's correction is (track_hold.hpp: the Locomotion
// Engine's ramp replans on every new goal).
//
// Core layer: no allocation once built (the path's capacity is reserved),
// no I/O; followPath() throws and logs nothing. The nearest point is sought
// only forwards of the last one and within a window of the lookahead, so a
// path that crosses itself is walked in its order.

#include <cstddef>
#include <span>
#include <vector>

#include "leggo/control/state_estimator.hpp"
#include "leggo/trajectory/tip_state.hpp"

namespace leggo::control {

/// One point of a path, odometry (or world) frame.
struct Waypoint {
  double x = 0.0, y = 0.0;  ///< m
  double heading = 0.0;     ///< rad in [-π, π], the body's heading there (only if has_heading)
  bool has_heading = false;
};

struct PathFollowerParams {
  // From config/controller.yaml's path_follower section (no defaults here).
  double lookahead = 0.0;                 ///< m, how far along the path the carrot runs
  double max_lateral_acceleration = 0.0;  ///< m/s², v² |κ| where the path turns
  double max_yaw_rate = 0.0;              ///< rad/s, largest yaw rate asked
  double heading_gain = 0.0;              ///< 1/s, heading error to yaw rate
  double goal_deceleration = 0.0;         ///< m/s², the slowing before the goal
  double heading_tolerance = 0.0;         ///< rad, the goal's heading reached
  double update_interval = 0.0;           ///< s between new twists (held between)
};

/// Why a path is refused (setPath).
enum class PathError { None, TooFewPoints, TooManyPoints, NotFinite, RepeatedPoint, HeadingOutOfRange, BadSpeed, BadTolerance };
/// A sentence for the error, for a message ("" for None).
const char* describe(PathError error);

struct PathFollowerData {
  /// Waypoints a path may have: a Nav2 plan of 100 m at 2.5 cm spacing.
  static constexpr std::size_t kCapacity = 4096;
  /// Two waypoints closer than this are one point repeated, m.
  static constexpr double kMinSpacing = 1e-3;
  /// A body this close to the goal is on it, closing in or not, m.
  static constexpr double kOnGoal = 0.01;
  PathFollowerData();  // reserves the capacity

  std::vector<Waypoint> points;  ///< the path
  std::vector<double> arc;       ///< m, arc length at each point
  double speed = 0.0;            ///< m/s, along the path
  double goal_tolerance = 0.0;   ///< m
  bool active = false;           ///< a path is being followed (until arrival or clear)
  bool arrived = false;          ///< the goal was reached (and the path is no longer active)
  std::size_t segment = 0;       ///< the segment the body was nearest, last update
  double along = 0.0;            ///< m, arc length to the body's nearest point
  double cross_track = 0.0;      ///< m, the body to the left of the path (estimate)
  double heading_error = 0.0;    ///< rad, target heading less the body's
  double goal_distance = 0.0;    ///< m, the body from the last point, last update
  bool at_goal = false;          ///< on the goal's position (turning to its heading, if it gives one)
  trajectory::Twist twist;       ///< what the follower asks, held between updates
  double since_update = 0.0;     ///< s since the last update (infinite: update at once)
};

/// Take `points` as the path to follow at `speed` (m/s), arriving within
/// `goal_tolerance` (m) of the last; the follower starts from the body's
/// nearest point on its next update. Refused (the data unchanged) for fewer
/// than 2 or more than kCapacity points, a non-finite value, two
/// consecutive points within kMinSpacing, a heading outside [-π, π], or a
/// speed or tolerance not positive and finite. No allocation.
PathError setPath(PathFollowerData& data, std::span<const Waypoint> points, double speed, double goal_tolerance);
/// Stop following (the twist handed on is zero from now).
void clearPath(PathFollowerData& data);

/// The twist to walk this tick (body frame), against the estimate; zero when
/// no path is active or the estimate is not valid. `dt`: the control period, s.
trajectory::Twist followPath(const PathFollowerParams& params, PathFollowerData& data, const BodyEstimate& estimate,
                             double dt);

}  // namespace leggo::control
