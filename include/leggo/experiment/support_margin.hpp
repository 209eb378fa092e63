#pragma once
// The static stability margin: how far the centre of mass's ground
// projection lies inside the support polygon (the convex hull of the feet
// on the ground), m; negative when it lies outside, by that distance from
// the hull (a segment for two feet, a point for one). NaN with no foot
// down. Level ground is assumed (projection along world z). Scores how a
// body shift over five legs moves the centre of mass away from the edge.

#include <Eigen/Core>

#include <array>

#include "leggo/model/robot_model.hpp"

namespace leggo::experiment {

double supportMargin(const std::array<Eigen::Vector2d, model::kNumLegs>& feet,
                     const std::array<bool, model::kNumLegs>& down, const Eigen::Vector2d& com);

}  // namespace leggo::experiment
