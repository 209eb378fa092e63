#include "leggo/experiment/support_margin.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "leggo/model/convex_hull.hpp"

namespace leggo::experiment {
namespace {

double distanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double u = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + u * ab - p).norm();
}

}  // namespace

double supportMargin(const std::array<Eigen::Vector2d, model::kNumLegs>& feet,
                     const std::array<bool, model::kNumLegs>& down, const Eigen::Vector2d& com) {
  std::vector<Eigen::Vector2d> pts;
  for (std::size_t i = 0; i < feet.size(); ++i)
    if (down[i]) pts.push_back(feet[i]);
  if (pts.empty()) return std::numeric_limits<double>::quiet_NaN();
  const std::vector<Eigen::Vector2d> hull = model::convexHull(std::move(pts));
  if (hull.size() == 1) return -(hull[0] - com).norm();
  double nearest = std::numeric_limits<double>::infinity();
  bool inside = hull.size() >= 3;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector2d& a = hull[i];
    const Eigen::Vector2d& b = hull[(i + 1) % hull.size()];
    nearest = std::min(nearest, distanceToSegment(com, a, b));
    if (model::cross(a, b, com) < 0.0) inside = false;  // right of a counter-clockwise edge
  }
  return inside ? nearest : -nearest;
}

}  // namespace leggo::experiment
