#include "leggo/sim/height_scanner.hpp"

#include <algorithm>
#include <cmath>

namespace leggo::sim {

HeightScanner::HeightScanner(const HeightScanSpec& spec, std::uint64_t seed)
    : spec_(spec), stream_seed_(seed ^ 0x9e3779b97f4a7c15ULL), noise_(stream_seed_) {}

void HeightScanner::reset() {
  noise_ = GaussianNoise(stream_seed_);
  next_ = 0.0;
  queue_.clear();
  delivered_ = plant::HeightScan{};
}

bool HeightScanner::tick(const mjModel* model, const mjData* data, double t, const Eigen::Vector3d& position,
                         const Eigen::Quaterniond& orientation) {
  if (!enabled()) return false;
  if (t + 1e-9 >= next_) {
    next_ = t + 1.0 / spec_.rate;
    scan(model, data, t, position, orientation, taken_);
    queue_.push(taken_, delivered_);
  }
  return queue_.deliver(t, spec_.latency, delivered_);
}

// Each ray from the lidar towards a point of the grid (laid out in the
// body's heading, level) a stance height below the body; its first hit, if
// it is the ground's (the world body's geoms) and within range, with the
// range's noise, back in the body frame.
void HeightScanner::scan(const mjModel* model, const mjData* data, double t, const Eigen::Vector3d& position,
                         const Eigen::Quaterniond& orientation, plant::HeightScan& out) {
  out.stamp = t;
  out.count = 0;
  const Eigen::Matrix3d r = orientation.toRotationMatrix();
  const Eigen::Vector3d origin = position + r * spec_.mount;
  const Eigen::Vector3d forward = Eigen::Vector3d(r(0, 0), r(1, 0), 0.0).normalized();
  const Eigen::Vector3d left(-forward.y(), forward.x(), 0.0);
  constexpr double kBelow = 0.4;  // m under the body's origin the grid is aimed at: about its stance height
  for (int i = 0; i < spec_.rows; ++i) {
    const double ahead = spec_.rows > 1 ? spec_.near + (spec_.far - spec_.near) * i / (spec_.rows - 1) : spec_.near;
    for (int j = 0; j < spec_.columns; ++j) {
      const double across = spec_.columns > 1 ? -spec_.half_width + 2.0 * spec_.half_width * j / (spec_.columns - 1) : 0.0;
      const Eigen::Vector3d aim = position + ahead * forward + across * left - Eigen::Vector3d(0.0, 0.0, kBelow);
      const Eigen::Vector3d way = (aim - origin).normalized();
      const bool lost = spec_.dropout > 0.0 && noise_.uniform() < spec_.dropout;
      const double jitter = spec_.range_noise * noise_();
      if (lost || out.count >= plant::HeightScan::kMaxPoints) continue;
      mjtNum pnt[3] = {origin.x(), origin.y(), origin.z()}, vec[3] = {way.x(), way.y(), way.z()};
      int geom = -1;
      const double range = mj_ray(model, data, pnt, vec, nullptr, 1, -1, &geom);
      if (range < 0.0 || range > spec_.max_range || geom < 0 || model->geom_bodyid[geom] != 0) continue;
      const Eigen::Vector3d hit = origin + (range + jitter) * way;
      out.points[static_cast<std::size_t>(out.count++)] = (r.transpose() * (hit - position)).cast<float>();
    }
  }
}

}  // namespace leggo::sim
