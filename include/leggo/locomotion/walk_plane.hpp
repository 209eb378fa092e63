#pragma once
// The walk plane: the plane through the ground the feet last found, and the
// frames it is posed in. The body poses to it (its z along the plane's
// normal, up to a share of the slope and a tilt limit) and the footholds
// follow it, so that on a slope the legs stand as on level ground instead
// of the downhill ones reaching down and the uphill ones folding up.
//
// Heights are along the vertical (gravity-referenced, so a body that rocks
// at a touchdown does not tilt the plane) over horizontal coordinates in the
// level frame: the body frame turned about its x and y axes until its z is
// the vertical (same heading). Core layer: fixed-size arithmetic, no
// allocation.

#include <Eigen/Core>
#include <array>

#include "leggo/model/robot_model.hpp"

namespace leggo::locomotion {

/// z = offset + gradient · (x, y), level frame.
struct WalkPlane {
  Eigen::Vector2d gradient = Eigen::Vector2d::Zero();  ///< dz/dx, dz/dy (tangent of the slope each way)
  double offset = 0.0;                                 ///< m
};

/// The least-squares plane through the points (level frame). False, and
/// `plane` unchanged, when they do not span a plane (all on a line).
bool fitWalkPlane(const std::array<Eigen::Vector3d, model::kNumLegs>& points, WalkPlane& plane);

/// The rotation taking body-frame vectors to the level frame, for `up` the
/// vertical in the body frame (unit). Its third row is `up`.
Eigen::Matrix3d levelFromBody(const Eigen::Vector3d& up);

/// The unit normal of a plane of this gradient (level frame, pointing up).
Eigen::Vector3d planeNormal(const Eigen::Vector2d& gradient);

/// `gradient` scaled by `share` and then, if steeper than `max_tilt` (rad),
/// cut to it along the same direction: the part of a slope the body poses to.
Eigen::Vector2d posedGradient(const Eigen::Vector2d& gradient, double share, double max_tilt);

}  // namespace leggo::locomotion
