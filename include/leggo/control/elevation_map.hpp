#pragma once
// A robot-centric elevation map: the ground's height on a grid in the
// odometry frame, from the lidar's height scans placed with the state
// estimate. A ring of kMapCells × kMapCells cells: a cell holds the grid
// coordinates it was last written for, so the map scrolls with the robot
// without moving anything (a cell the robot has left behind is taken over
// by the next one that falls on it, and reads unknown meanwhile for its old
// place). Each cell's height is the mean of its last few hits (at most
// kMaxHits: a new hit counts for at least 1/kMaxHits, so the map follows the
// ground once the estimate has drifted). Core layer: fixed size,
// preallocated, no allocation; an update costs one pass over the scan's
// points and runs in the control tick when a scan arrives.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <climits>
#include <cstdint>

#include "leggo/plant/height_scan.hpp"

namespace leggo::control {

inline constexpr int kMapCells = 64;  ///< per side: 2.56 m at 4 cm, twice the scan's reach
inline constexpr int kMaxHits = 8;

struct ElevationMapParams {
  double resolution = 0.0;  ///< m, a cell's side (config/controller.yaml, perception)
};

struct MapCell {
  int ix = INT_MIN, iy = INT_MIN;  ///< the grid coordinates this cell holds
  float height = 0.0f;             ///< m, odometry frame
  std::uint8_t hits = 0;           ///< 0: unknown
};

struct ElevationMapData {
  std::array<MapCell, kMapCells * kMapCells> cells{};
  double stamp = -1.0;  ///< s, the latest scan's
  int scans = 0;
};

/// Adds a scan, its points placed with the body's pose at the scan's time
/// (odometry frame).
void updateElevationMap(const ElevationMapParams& params, ElevationMapData& data, const plant::HeightScan& scan,
                        const Eigen::Vector3d& position, const Eigen::Quaterniond& orientation);

/// The height at odometry (x, y), m; false where the map does not know it.
bool elevationAt(const ElevationMapParams& params, const ElevationMapData& data, double x, double y, double& height);

/// The highest known height on the cells a straight line from `a` to `b`
/// (odometry x, y) crosses; false when it crosses none the map knows.
bool highestAlong(const ElevationMapParams& params, const ElevationMapData& data, const Eigen::Vector2d& a,
                  const Eigen::Vector2d& b, double& height);

/// Whether the ground around `at` (odometry x, y) is known and has no edge:
/// its height known, and every known height at `margin` from it along
/// `way` (a unit vector) and across it, and halfway along it, within `step`
/// of its own. Halfway too, along the way: a riser just short of the margin's
/// reach would otherwise be missed between the cells.
bool flatAround(const ElevationMapParams& params, const ElevationMapData& data, const Eigen::Vector2d& at,
                const Eigen::Vector2d& way, double margin, double step);

}  // namespace leggo::control
