#include "leggo/control/perceived_ground.hpp"

#include <algorithm>
#include <cmath>

namespace leggo::control {

Eigen::Vector2d footholdOffEdges(const PerceptionParams& params, const ElevationMapData& map,
                                 const Eigen::Vector2d& at, const Eigen::Vector2d& way) {
  const ElevationMapParams grid{params.resolution};
  if (!(params.edge_shift_max > 0.0) || !(params.resolution > 0.0)) return at;
  double own = 0.0;
  const bool own_known = elevationAt(grid, map, at.x(), at.y(), own);
  // Candidates a cell apart, nearest first, the one short of the foothold
  // before the one past it; first those on the ground the foothold itself
  // is on (a foot set back from a stair's nose, or on from a riser's foot,
  // stays on its tread and its swing as planned), then the others (each
  // candidate is tested once). Bounded: the farthest is edge_shift_max.
  const int most = static_cast<int>(std::floor(params.edge_shift_max / params.resolution + 1e-9));
  for (int pass = own_known ? 0 : 1; pass < 2; ++pass) {
    for (int k = 0; k <= 2 * most; ++k) {
      const int step = (k + 1) / 2 * (k % 2 == 1 ? -1 : 1);
      const Eigen::Vector2d candidate = at + way * (step * params.resolution);
      double h = 0.0;
      const bool own_level = own_known && elevationAt(grid, map, candidate.x(), candidate.y(), h) &&
                             std::abs(h - own) <= params.edge_step;
      if (own_level != (pass == 0)) continue;
      if (flatAround(grid, map, candidate, way, params.edge_margin, params.edge_step)) return candidate;
    }
  }
  return at;
}

void perceiveFootholds(const PerceptionParams& params, const ElevationMapData& map, const BodyEstimate& body,
                       const Eigen::Vector3d& shift, double foot_radius, const locomotion::LocomotionModel& model,
                       locomotion::LocomotionData& data) {
  const ElevationMapParams grid{params.resolution};
  const Eigen::Matrix3d r = body.orientation.normalized().toRotationMatrix();
  const Eigen::Vector3d ground_velocity(body.velocity.x(), body.velocity.y(), 0.0);
  for (int i = 0; i < model::kNumLegs; ++i) {
    const locomotion::LegData& leg = data.legs[static_cast<std::size_t>(i)];
    // The swing's ends are in the body's frame where the body is at liftoff
    // and at touchdown, not where it is now: for a swing under way, those
    // are found by running the body on at its estimated ground velocity
    // (half a stride, on a swing's first tick, at a steady walk).
    const gait::LegTiming& timing = data.generator.leg(i);
    const bool timed = leg.swinging && timing.swing_rate > 0.0;
    const double since = timed ? timing.swing_progress / timing.swing_rate : 0.0;
    const double until = timed ? (1.0 - timing.swing_progress) / timing.swing_rate : 0.0;
    // Odometry frame: the gait's foothold (the target less the shift it
    // was planned with), and where the swing left the ground.
    Eigen::Vector3d gait_foothold = leg.target.touchdown.position - shift;
    gait_foothold.head<2>() -= leg.planned_shift;
    const Eigen::Vector3d planned = body.position + ground_velocity * until + r * gait_foothold;
    const Eigen::Vector3d from = body.position - ground_velocity * since + r * (leg.target.liftoff_point - shift);
    // Off an edge, along the swing's way (the body's heading for a swing
    // that goes nowhere).
    Eigen::Vector2d way = (planned - from).head<2>();
    if (way.norm() < params.resolution) way = r.col(0).head<2>();
    way = way.norm() > 0.0 ? Eigen::Vector2d(way.normalized()) : Eigen::Vector2d::UnitX();
    const Eigen::Vector2d moved = footholdOffEdges(params, map, planned.head<2>(), way);
    const Eigen::Vector3d odom_shift(moved.x() - planned.x(), moved.y() - planned.y(), 0.0);
    locomotion::setPerceivedShift(data, i, (r.transpose() * odom_shift).head<2>());
    const Eigen::Vector3d to(moved.x(), moved.y(), planned.z());
    double at = 0.0, start = 0.0, peak = 0.0;
    const bool known = elevationAt(grid, map, to.x(), to.y(), at);
    if (!known) {
      locomotion::setPerceivedGround(data, i, false, 0.0, 0.0);
      continue;
    }
    // The foot's centre on that ground, along the vertical from the body's
    // origin, less the nominal foothold's height: as a touchdown measures it.
    const double ground = at + foot_radius - body.position.z() - model.nominalFoothold(i).z();
    if (std::abs(ground - leg.ground) <= params.min_step) {  // not a step: the blind plan stands
      locomotion::setPerceivedGround(data, i, false, 0.0, 0.0);
      continue;
    }
    if (!elevationAt(grid, map, from.x(), from.y(), start)) start = at;
    if (!highestAlong(grid, map, from.head<2>(), to.head<2>(), peak)) peak = at;
    locomotion::setPerceivedGround(data, i, true, ground, peak - std::max(at, start));
  }
}

}  // namespace leggo::control
