#pragma once
// The convex hull of points in a plane (Andrew's monotone chain), for the
// support polygons of feet: the gait table's static margins and the
// simulator's support margin share it.

#include <Eigen/Core>

#include <vector>

namespace leggo::model {

/// Counter-clockwise, collinear points dropped; fewer than three points come
/// back sorted (by x, then y) as they are.
std::vector<Eigen::Vector2d> convexHull(std::vector<Eigen::Vector2d> points);

/// (a − o) × (b − o): positive when b lies left of the line o → a.
inline double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

}  // namespace leggo::model
