// The elevation map on synthetic scans: heights placed with the body's
// pose (checked against the pose applied here by hand), the mean of a
// cell's hits, unknown where nothing was scanned, a cell taken over when
// the map scrolls past it, the highest height along a line, the edges
// around a foothold and the nearest foothold off them, no allocation.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "leggo/control/elevation_map.hpp"
#include "leggo/control/perceived_ground.hpp"
#include "leggo/diagnostics/alloc_counter.hpp"

namespace leggo::control {
namespace {

const ElevationMapParams kParams{0.04};

// A step 0.15 m high at x = 0.5 (odometry frame), sampled on a grid of body
// frame points for a body at `position` turned by `yaw` and pitched.
plant::HeightScan stepScan(const Eigen::Vector3d& position, const Eigen::Quaterniond& q) {
  plant::HeightScan scan;
  scan.stamp = 1.0;
  for (int i = 0; i < 20; ++i) {
    for (int j = 0; j < 20; ++j) {
      const double x = 0.02 + 0.04 * i, y = -0.4 + 0.04 * j;  // odometry: cell centres
      const Eigen::Vector3d world(x, y, x >= 0.5 ? 0.15 : 0.0);
      scan.points[static_cast<std::size_t>(scan.count++)] = (q.inverse() * (world - position)).cast<float>();
    }
  }
  return scan;
}

TEST(ElevationMap, HeightsArePlacedWithTheBodysPoseAndUnknownWhereNotScanned) {
  const Eigen::Vector3d position(0.1, -0.05, 0.42);
  const Eigen::Quaterniond q = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitY());
  ElevationMapData map;
  updateElevationMap(kParams, map, stepScan(position, q), position, q);
  double h = 0.0;
  ASSERT_TRUE(elevationAt(kParams, map, 0.3, 0.0, h));
  EXPECT_NEAR(h, 0.0, 1e-6);
  ASSERT_TRUE(elevationAt(kParams, map, 0.7, 0.1, h));
  EXPECT_NEAR(h, 0.15, 1e-6);
  EXPECT_FALSE(elevationAt(kParams, map, -0.3, 0.0, h));  // behind the scan
  EXPECT_FALSE(elevationAt(kParams, map, 0.3, 0.9, h));   // beside it
  EXPECT_EQ(map.scans, 1);
  EXPECT_EQ(map.stamp, 1.0);
}

TEST(ElevationMap, ACellIsTheMeanOfItsLatestHits) {
  ElevationMapData map;
  const Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  const Eigen::Quaterniond level = Eigen::Quaterniond::Identity();
  plant::HeightScan scan;
  scan.count = 1;
  for (double z : {0.10, 0.12, 0.14}) {
    scan.points[0] = Eigen::Vector3f(0.01f, 0.01f, static_cast<float>(z));
    updateElevationMap(kParams, map, scan, origin, level);
  }
  double h = 0.0;
  ASSERT_TRUE(elevationAt(kParams, map, 0.02, 0.02, h));
  EXPECT_NEAR(h, 0.12, 1e-6);
  // After many hits at a new height, each counts for 1/kMaxHits: the cell follows.
  scan.points[0].z() = 0.3f;
  for (int k = 0; k < 60; ++k) updateElevationMap(kParams, map, scan, origin, level);
  ASSERT_TRUE(elevationAt(kParams, map, 0.02, 0.02, h));
  EXPECT_NEAR(h, 0.3, 1e-3);
}

TEST(ElevationMap, ScrollingPastACellTakesItOver) {
  ElevationMapData map;
  plant::HeightScan scan;
  scan.count = 1;
  scan.points[0] = Eigen::Vector3f(0.01f, 0.01f, 0.2f);
  updateElevationMap(kParams, map, scan, Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity());
  // The same ring slot, one map's width further on.
  const double width = kMapCells * kParams.resolution;
  scan.points[0] = Eigen::Vector3f(static_cast<float>(width + 0.01), 0.01f, 0.5f);
  updateElevationMap(kParams, map, scan, Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity());
  double h = 0.0;
  EXPECT_FALSE(elevationAt(kParams, map, 0.01, 0.01, h));
  ASSERT_TRUE(elevationAt(kParams, map, width + 0.01, 0.01, h));
  EXPECT_NEAR(h, 0.5, 1e-6);
}

TEST(ElevationMap, TheHighestHeightAlongALineFindsTheStepItCrosses) {
  ElevationMapData map;
  const Eigen::Quaterniond level = Eigen::Quaterniond::Identity();
  const Eigen::Vector3d origin(0.0, 0.0, 0.4);
  updateElevationMap(kParams, map, stepScan(origin, level), origin, level);
  double h = 0.0;
  ASSERT_TRUE(highestAlong(kParams, map, {0.1, 0.0}, {0.45, 0.0}, h));
  EXPECT_NEAR(h, 0.0, 1e-6);
  ASSERT_TRUE(highestAlong(kParams, map, {0.1, 0.0}, {0.6, 0.05}, h));
  EXPECT_NEAR(h, 0.15, 1e-6);
  EXPECT_FALSE(highestAlong(kParams, map, {-0.6, 0.0}, {-0.2, 0.0}, h));
}

// The step of stepScan as the map holds it: its cells' centres are on the
// scan's points, so the edge lies at x = 0.48, between the cells centred at
// 0.46 and 0.50.
ElevationMapData mappedStep() {
  ElevationMapData map;
  const Eigen::Quaterniond level = Eigen::Quaterniond::Identity();
  const Eigen::Vector3d origin(0.0, 0.0, 0.4);
  updateElevationMap(kParams, map, stepScan(origin, level), origin, level);
  return map;
}

TEST(ElevationMap, AFootholdIsOnAnEdgeWhenGroundWithinTheMarginDiffers) {
  const ElevationMapData map = mappedStep();
  const Eigen::Vector2d x = Eigen::Vector2d::UnitX(), y = Eigen::Vector2d::UnitY();
  EXPECT_TRUE(flatAround(kParams, map, {0.30, 0.0}, x, 0.06, 0.06));   // the lower ground, 0.18 short of the edge
  EXPECT_FALSE(flatAround(kParams, map, {0.44, 0.0}, x, 0.06, 0.06));  // the riser 0.04 ahead
  EXPECT_TRUE(flatAround(kParams, map, {0.62, 0.0}, x, 0.06, 0.06));   // on the upper ground
  EXPECT_FALSE(flatAround(kParams, map, {0.52, 0.0}, x, 0.06, 0.06));  // its nose 0.04 behind
  EXPECT_FALSE(flatAround(kParams, map, {0.44, 0.0}, y, 0.06, 0.06));  // across the way too
  EXPECT_TRUE(flatAround(kParams, map, {0.44, 0.0}, x, 0.06, 0.2));    // a step under edge_step is no edge
  EXPECT_FALSE(flatAround(kParams, map, {-0.3, 0.0}, x, 0.06, 0.06));  // unknown ground
}

PerceptionParams edgeSearch(double shift_max) {
  PerceptionParams p;
  p.resolution = kParams.resolution;
  p.edge_margin = 0.06;
  p.edge_step = 0.06;
  p.edge_shift_max = shift_max;
  return p;
}

TEST(PerceivedGround, AFootholdOnAnEdgeMovesToTheNearestFlatGroundOnItsOwnLevel) {
  const ElevationMapData map = mappedStep();
  const Eigen::Vector2d way = Eigen::Vector2d::UnitX();
  // Short of the riser: back on the lower ground (0.42 still sees the riser
  // at 0.48; 0.50 is flat enough but on the upper ground), by two cells.
  const Eigen::Vector2d short_of_it = footholdOffEdges(edgeSearch(0.08), map, {0.46, 0.0}, way);
  EXPECT_NEAR(short_of_it.x(), 0.38, 1e-9);
  EXPECT_NEAR(short_of_it.y(), 0.0, 1e-9);
  // On the nose: on along the upper ground, one cell.
  EXPECT_NEAR(footholdOffEdges(edgeSearch(0.08), map, {0.50, 0.0}, way).x(), 0.54, 1e-9);
  // Flat already, or nothing flat within reach: where it was.
  EXPECT_NEAR(footholdOffEdges(edgeSearch(0.08), map, {0.30, 0.0}, way).x(), 0.30, 1e-12);
  EXPECT_NEAR(footholdOffEdges(edgeSearch(0.04), map, {0.46, 0.0}, way).x(), 0.46, 1e-12);
  EXPECT_NEAR(footholdOffEdges(edgeSearch(0.0), map, {0.46, 0.0}, way).x(), 0.46, 1e-12);
  // Each foothold found is flat, as flatAround judges it.
  EXPECT_TRUE(flatAround(kParams, map, short_of_it, way, 0.06, 0.06));
}

TEST(ElevationMap, UpdatesAndQueriesAllocateNothing) {
  ElevationMapData map;
  const Eigen::Quaterniond level = Eigen::Quaterniond::Identity();
  const plant::HeightScan scan = stepScan(Eigen::Vector3d(0, 0, 0.4), level);
  const diagnostics::AllocationCounter counter;
  double h = 0.0, sum = 0.0;
  for (int k = 0; k < 100; ++k) {
    updateElevationMap(kParams, map, scan, Eigen::Vector3d(0.01 * k, 0, 0.4), level);
    if (highestAlong(kParams, map, {0.0, 0.0}, {0.6, 0.0}, h)) sum += h;
    sum += footholdOffEdges(edgeSearch(0.08), map, {0.46 + 0.01 * k, 0.0}, Eigen::Vector2d::UnitX()).x();
  }
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_GT(sum, 0.0);
}

}  // namespace
}  // namespace leggo::control
