#pragma once
// What the elevation map tells the Locomotion Engine (perception): for each
// leg, the ground at the foothold its swing is planned to (the engine's
// latest target, taken to the odometry frame with the state estimate) and
// the highest ground on the way there from where the swing left, in the
// engine's terms (locomotion::setPerceivedGround). Core layer, no
// allocation: a few map lookups per leg per tick.

#include "leggo/control/elevation_map.hpp"
#include "leggo/control/state_estimator.hpp"
#include "leggo/locomotion/locomotion_engine.hpp"

namespace leggo::control {

/// `shift`: how far the engine's frame is from the body's (the five-leg
/// body shift; the engine's positions less it are the body frame's).
/// `foot_radius`: m, the map holds the ground's surface, the engine the
/// foot's centre.
/// `min_step`: a map height within this of the ground the leg last found
/// is taken for that ground (the map's noise): the leg plans blind.
void perceiveFootholds(const ElevationMapParams& params, const ElevationMapData& map, const BodyEstimate& body,
                       const Eigen::Vector3d& shift, double foot_radius, double min_step,
                       const locomotion::LocomotionModel& model, locomotion::LocomotionData& data);

}  // namespace leggo::control
