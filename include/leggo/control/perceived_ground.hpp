#pragma once
// What the elevation map tells the Locomotion Engine (perception): for each
// leg, a foothold off any edge near the one the gait puts it at (the
// engine's latest target, taken to the odometry frame with the state
// estimate), the ground there and the highest ground on the way there from
// where the swing left, in the engine's terms (locomotion::setPerceivedGround
// and setPerceivedShift). Core layer, no allocation: a bounded number of map
// lookups per leg per tick.

#include "leggo/control/elevation_map.hpp"
#include "leggo/control/state_estimator.hpp"
#include "leggo/locomotion/locomotion_engine.hpp"

namespace leggo::control {

/// The lidar's height scans in an elevation map (config/controller.yaml,
/// `perception`; the closed loop only).
struct PerceptionParams {
  bool enabled = false;     ///< off: the scans are ignored and the closed loop is blind
  double resolution = 0.0;  ///< m, the elevation map's cell
  /// m: a map height within this of the ground the leg last found is taken
  /// for that ground (the map's noise), and the blind plan stands.
  double min_step = 0.0;
  /// m: a foothold stands on an edge when ground this far from its centre
  /// (along the swing's way and across it) differs from its own by more
  /// than `edge_step` (m).
  double edge_margin = 0.0;
  double edge_step = 0.0;
  /// m: the farthest a foothold is moved along the swing's way, back or on,
  /// to stand off an edge (0: footholds stay where the gait puts them).
  double edge_shift_max = 0.0;
};

/// `shift`: how far the engine's frame is from the body's (the five-leg
/// body shift; the engine's positions less it are the body frame's).
/// `foot_radius`: m, the map holds the ground's surface, the engine the
/// foot's centre.
void perceiveFootholds(const PerceptionParams& params, const ElevationMapData& map, const BodyEstimate& body,
                       const Eigen::Vector3d& shift, double foot_radius, const locomotion::LocomotionModel& model,
                       locomotion::LocomotionData& data);

/// The foothold nearest `at` (odometry x, y) along `way` (a unit vector),
/// within `params.edge_shift_max`, whose ground is known and has no edge
/// within `params.edge_margin` (flatAround); `at` itself when none has.
Eigen::Vector2d footholdOffEdges(const PerceptionParams& params, const ElevationMapData& map,
                                 const Eigen::Vector2d& at, const Eigen::Vector2d& way);

}  // namespace leggo::control
