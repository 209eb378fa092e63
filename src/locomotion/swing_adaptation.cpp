#include "leggo/locomotion/swing_adaptation.hpp"

#include <algorithm>
#include <cmath>

namespace leggo::locomotion {

double groundStep(const std::array<Eigen::Vector3d, model::kNumLegs>& points) {
  WalkPlane plane;
  return fitWalkPlane(points, plane) ? groundSpread(points, plane) : 0.0;
}

double groundSpread(const std::array<Eigen::Vector3d, model::kNumLegs>& points, const WalkPlane& plane) {
  double lo = 0.0, hi = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double off = points[i].z() - plane.offset - plane.gradient.dot(points[i].head<2>());
    lo = i == 0 ? off : std::min(lo, off);
    hi = i == 0 ? off : std::max(hi, off);
  }
  return hi - lo;
}

double rememberStep(double held, double found, double memory, double dt) {
  if (!(found <= held)) return std::isfinite(found) ? found : held;
  if (!(dt > 0.0) || !(memory > 0.0)) return held;
  return found + (held - found) * std::exp(-dt / memory);
}

double adaptedApex(double swing_height, const TerrainParams& terrain, double step, double raise) {
  double apex = swing_height;
  if (step + terrain.step_clearance > apex) apex = std::min(step + terrain.step_clearance, terrain.swing_height_max);
  if (raise > 0.0) apex = std::min(apex + raise, std::max(apex, terrain.swing_height_max));
  return apex;
}

}  // namespace leggo::locomotion
