#pragma once
// The simulated height scan: a grid of rays from a body-mounted lidar onto
// the ground ahead of and around the robot (MuJoCo's mj_ray against the
// terrain; a ray that meets the robot itself is occluded), taken at the
// lidar's rate, each hit's range with the lidar's noise, some rays lost,
// delivered a latency after it was taken (plant profile `height_scan`;
// none: no scanner). What it delivers is a plant::HeightScan, the message a
// robot's lidar driver would send. Fixed size after construction, no
// allocation per scan.

#include <cstdint>
#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "leggo/plant/height_scan.hpp"
#include "leggo/sim/gaussian_noise.hpp"
#include "leggo/sim/latency_queue.hpp"

namespace leggo::sim {

struct HeightScanSpec {
  double rate = 0.0;          ///< Hz, scans per second (0: no scanner)
  double latency = 0.0;       ///< s from a scan's time to its delivery
  int rows = 0;               ///< rays along the body's x
  int columns = 0;            ///< rays across it
  double near = 0.0;          ///< m ahead of the body's origin where the grid starts (negative: behind)
  double far = 0.0;           ///< m ahead where it ends
  double half_width = 0.0;    ///< m either side of the body's x axis
  Eigen::Vector3d mount = Eigen::Vector3d::Zero();  ///< m, the lidar in the body frame
  double range_noise = 0.0;   ///< m, σ of each hit's range
  double dropout = 0.0;       ///< share of rays returning nothing
  double max_range = 0.0;     ///< m, beyond it a ray returns nothing
};

class HeightScanner {
 public:
  /// `seed`: the run's sensor seed; the scanner draws from one of its own.
  HeightScanner(const HeightScanSpec& spec, std::uint64_t seed);
  bool enabled() const { return spec_.rate > 0.0; }
  void reset();
  /// Every control tick with the true body pose (world). True when a new
  /// scan was delivered this tick.
  bool tick(const mjModel* model, const mjData* data, double t, const Eigen::Vector3d& position,
            const Eigen::Quaterniond& orientation);
  const plant::HeightScan& output() const { return delivered_; }

 private:
  void scan(const mjModel* model, const mjData* data, double t, const Eigen::Vector3d& position,
            const Eigen::Quaterniond& orientation, plant::HeightScan& out);
  HeightScanSpec spec_;
  std::uint64_t stream_seed_;
  GaussianNoise noise_;
  double next_ = 0.0;
  LatencyQueue<plant::HeightScan, 4> queue_;
  plant::HeightScan taken_, delivered_;
};

}  // namespace leggo::sim
