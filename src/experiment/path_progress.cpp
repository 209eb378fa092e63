#include "leggo/experiment/path_progress.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "leggo/model/polyline.hpp"

namespace leggo::experiment {
namespace {
// Segments searched either side of the last nearest one: the body lags or
// leads the commanded path by metres at most, never jumps along it.
constexpr std::size_t kWindow = 250;  // 5 m at kSpacing
}  // namespace

void PathProgress::followGiven(const std::vector<Eigen::Vector2d>& polyline) {
  given_ = true;
  points_ = {polyline.front()};
  arc_ = {0.0};
  for (std::size_t i = 1; i < polyline.size(); ++i) {
    const Eigen::Vector2d a = polyline[i - 1], ab = polyline[i] - a;
    const int n = std::max(1, static_cast<int>(std::ceil(ab.norm() / kSpacing)));
    for (int k = 1; k <= n; ++k) {
      points_.push_back(a + (static_cast<double>(k) / n) * ab);
      arc_.push_back(arc_.back() + ab.norm() / n);
    }
  }
  ref_xy_ = polyline.front();
}

void PathProgress::add(double dt, const trajectory::Twist& command, const Eigen::Vector2d& xy, double yaw) {
  if (!started_) {
    if (command.isZero()) return;
    started_ = true;
    if (given_) return;
    ref_xy_ = xy;
    ref_yaw_ = yaw;
    points_ = {xy, xy};
    arc_ = {0.0, 0.0};
    return;  // the command starts moving the path from the next tick
  }
  if (given_) {
    advanceGiven(dt, command);
  } else {
    extendPath(dt, command);
  }
  findNearest(xy);
  const bool asked_to_move = std::hypot(command.vx, command.vy) > 0.0;
  if (progress_ > best_ + kStallStep) {
    best_ = progress_;
    moving_since_best_ = 0.0;
  } else if (asked_to_move) {
    moving_since_best_ += dt;
  }
  if (moving_since_best_ > stall_after_) stalled_ = true;
}

// The commanded twist integrated one tick; a new point every kSpacing of arc.
void PathProgress::extendPath(double dt, const trajectory::Twist& command) {
  const double c = std::cos(ref_yaw_), s = std::sin(ref_yaw_);
  ref_xy_ += dt * Eigen::Vector2d(c * command.vx - s * command.vy, s * command.vx + c * command.vy);
  ref_yaw_ += dt * command.wz;
  commanded_ += dt * std::hypot(command.vx, command.vy);
  points_.back() = ref_xy_;
  arc_.back() = commanded_;
  if (commanded_ - arc_[arc_.size() - 2] >= kSpacing) {
    points_.push_back(ref_xy_);
    arc_.push_back(commanded_);
  }
}

// Along a given path: the command's speed integrated, up to its end.
void PathProgress::advanceGiven(double dt, const trajectory::Twist& command) {
  commanded_ = std::min(arc_.back(), commanded_ + dt * std::hypot(command.vx, command.vy));
  const auto it = std::lower_bound(arc_.begin(), arc_.end(), commanded_);
  ref_xy_ = points_[static_cast<std::size_t>(std::min<std::ptrdiff_t>(it - arc_.begin(), std::ssize(arc_) - 1))];
}

void PathProgress::findNearest(const Eigen::Vector2d& xy) {
  const std::size_t segments = points_.size() - 1;
  const std::size_t lo = nearest_ > kWindow ? nearest_ - kWindow : 0;
  const std::size_t hi = std::min(segments, nearest_ + kWindow + 1);
  double best_d2 = std::numeric_limits<double>::infinity();
  for (std::size_t k = lo; k < hi; ++k) {
    const model::SegmentProjection near = model::projectOnSegment(points_[k], points_[k + 1], xy);
    const double d2 = near.offset.squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      nearest_ = k;
      progress_ = arc_[k] + near.share * (arc_[k + 1] - arc_[k]);
    }
  }
}

}  // namespace leggo::experiment
