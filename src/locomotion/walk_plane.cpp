#include "leggo/locomotion/walk_plane.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <cmath>

namespace leggo::locomotion {

bool fitWalkPlane(const std::array<Eigen::Vector3d, model::kNumLegs>& points, WalkPlane& plane) {
  // Normal equations of z = c + gx x + gy y, about the points' centroid so
  // that they are well conditioned whatever the coordinates' origin.
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : points) mean += p / static_cast<double>(points.size());
  Eigen::Matrix2d a = Eigen::Matrix2d::Zero();
  Eigen::Vector2d b = Eigen::Vector2d::Zero();
  for (const Eigen::Vector3d& p : points) {
    const Eigen::Vector2d xy = (p - mean).head<2>();
    a += xy * xy.transpose();
    b += xy * (p.z() - mean.z());
  }
  // Collinear (or coincident) points: the spread across the line is nil.
  const double det = a.determinant();
  if (!(det > 1e-12 * (a.trace() * a.trace() + 1e-30))) return false;
  const Eigen::Vector2d g = a.ldlt().solve(b);
  if (!g.allFinite()) return false;
  plane.gradient = g;
  plane.offset = mean.z() - g.dot(mean.head<2>());
  return true;
}

Eigen::Matrix3d levelFromBody(const Eigen::Vector3d& up) {
  // The shortest rotation taking `up` to z (no turn about the vertical).
  const Eigen::Quaterniond q = Eigen::Quaterniond::FromTwoVectors(up, Eigen::Vector3d::UnitZ());
  return q.toRotationMatrix();
}

Eigen::Vector3d planeNormal(const Eigen::Vector2d& gradient) {
  return Eigen::Vector3d(-gradient.x(), -gradient.y(), 1.0).normalized();
}

Eigen::Vector2d posedGradient(const Eigen::Vector2d& gradient, double share, double max_tilt) {
  Eigen::Vector2d g = share * gradient;
  const double steepest = std::tan(max_tilt);
  const double n = g.norm();
  if (n > steepest) g *= steepest / n;
  return g;
}

}  // namespace leggo::locomotion
