#include "leggo/control/perceived_ground.hpp"

#include <algorithm>
#include <cmath>

namespace leggo::control {

void perceiveFootholds(const ElevationMapParams& params, const ElevationMapData& map, const BodyEstimate& body,
                       const Eigen::Vector3d& shift, double foot_radius, double min_step,
                       const locomotion::LocomotionModel& model, locomotion::LocomotionData& data) {
  const Eigen::Matrix3d r = body.orientation.normalized().toRotationMatrix();
  for (int i = 0; i < model::kNumLegs; ++i) {
    const locomotion::LegData& leg = data.legs[static_cast<std::size_t>(i)];
    // Odometry frame: the foothold, and (for a step) where the swing left the ground.
    const Eigen::Vector3d to = body.position + r * (leg.target.touchdown.position - shift);
    double at = 0.0, start = 0.0, peak = 0.0;
    const bool known = elevationAt(params, map, to.x(), to.y(), at);
    if (!known) {
      locomotion::setPerceivedGround(data, i, false, 0.0, 0.0);
      continue;
    }
    // The foot's centre on that ground, along the vertical from the body's
    // origin, less the nominal foothold's height: as a touchdown measures it.
    const double ground = at + foot_radius - body.position.z() - model.nominalFoothold(i).z();
    if (std::abs(ground - leg.ground) <= min_step) {  // not a step: the blind plan stands
      locomotion::setPerceivedGround(data, i, false, 0.0, 0.0);
      continue;
    }
    const Eigen::Vector3d from = body.position + r * (leg.target.liftoff_point - shift);
    if (!elevationAt(params, map, from.x(), from.y(), start)) start = at;
    if (!highestAlong(params, map, from.head<2>(), to.head<2>(), peak)) peak = at;
    locomotion::setPerceivedGround(data, i, true, ground, peak - std::max(at, start));
  }
}

}  // namespace leggo::control
