#include "leggo/gait/gait_support.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "leggo/model/convex_hull.hpp"

namespace leggo::gait {
namespace {

double frac(double x) { return x - std::floor(x); }

// Signed distance from q to the nearest edge line of a counter-clockwise
// hull: the smallest over edges of the distance to the left of each edge.
double insideMargin(const std::vector<Eigen::Vector2d>& hull, const Eigen::Vector2d& q) {
  if (hull.size() < 3) return -std::numeric_limits<double>::infinity();
  double margin = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector2d& a = hull[i];
    const Eigen::Vector2d& b = hull[(i + 1) % hull.size()];
    margin = std::min(margin, model::cross(a, b, q) / (b - a).norm());
  }
  return margin;
}

}  // namespace

std::vector<SupportInterval> supportIntervals(const GaitSpec& gait) {
  std::vector<double> events = {0.0, 1.0};
  for (double o : gait.offset) {
    events.push_back(frac(o));
    events.push_back(frac(o + gait.duty_factor));
  }
  std::sort(events.begin(), events.end());
  std::vector<SupportInterval> out;
  for (std::size_t k = 0; k + 1 < events.size(); ++k) {
    if (events[k + 1] - events[k] < 1e-12) continue;
    SupportInterval s;
    s.from = events[k];
    s.to = events[k + 1];
    const double mid = 0.5 * (s.from + s.to);
    for (std::size_t i = 0; i < s.stance.size(); ++i) {
      s.stance[i] = frac(mid - gait.offset[i]) < gait.duty_factor;
      s.count += s.stance[i] ? 1 : 0;
    }
    out.push_back(s);
  }
  return out;
}

int minimumSupport(const GaitSpec& gait) {
  int fewest = model::kNumLegs;
  for (const auto& s : supportIntervals(gait)) fewest = std::min(fewest, s.count);
  return fewest;
}

double staticStabilityMargin(const GaitSpec& gait, const std::array<Eigen::Vector2d, model::kNumLegs>& footholds,
                             const Eigen::Vector2d& com, double* phase) {
  double worst = std::numeric_limits<double>::infinity();
  for (const auto& s : supportIntervals(gait)) {
    std::vector<Eigen::Vector2d> feet;
    for (std::size_t i = 0; i < footholds.size(); ++i)
      if (s.stance[i]) feet.push_back(footholds[i]);
    const double m = insideMargin(model::convexHull(feet), com);
    if (m < worst) {
      worst = m;
      if (phase != nullptr) *phase = 0.5 * (s.from + s.to);
    }
  }
  return worst;
}

}  // namespace leggo::gait
