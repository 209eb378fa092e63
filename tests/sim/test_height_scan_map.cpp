// The height scanner on MuJoCo's terrain, and the elevation map built from
// its scans, against the terrain's exact heights (the sampler the
// heightfield was generated from, not the rays): a noiseless scan's hits
// lie on the ground; the map, scanned from poses along the robot's way,
// holds the ground's height where it was scanned and nothing where it was
// not; the shipped scanner's noise and dropouts stay within its figures.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "leggo/control/elevation_map.hpp"
#include "leggo/model/leg_kinematics.hpp"
#include "leggo/sim/height_scanner.hpp"
#include "sim_fixtures.hpp"

namespace leggo::sim {
namespace {

TerrainSpec rocks() {
  TerrainSpec t;
  t.type = "rough";
  t.length = 6.0;
  t.rock_height = 0.08;
  t.rock_density = 4.0;
  return t;
}

HeightScanSpec shippedScanner() { return test::simOptions("realistic").plant.height_scan; }

TEST(HeightScanner, ANoiselessScansHitsLieOnTheGround) {
  Simulator sim(test::bruce(), rocks(), test::simOptions());
  mj_forward(sim.model(), sim.data());
  HeightScanSpec spec = shippedScanner();
  ASSERT_GT(spec.rate, 0.0) << "the realistic plant has no height scanner";
  spec.range_noise = spec.dropout = spec.latency = 0.0;
  HeightScanner scanner(spec, 1);
  const Eigen::Vector3d body(3.0, 0.2, 0.45);
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()));
  ASSERT_TRUE(scanner.tick(sim.model(), sim.data(), 0.0, body, q));
  const plant::HeightScan& scan = scanner.output();
  EXPECT_EQ(scan.count, spec.rows * spec.columns);  // the robot stands at the origin, out of these rays' way
  for (int k = 0; k < scan.count; ++k) {
    const Eigen::Vector3d p = body + q * scan.points[static_cast<std::size_t>(k)].cast<double>();
    EXPECT_NEAR(p.z(), sim.groundHeight(p.x(), p.y()), 6e-3) << p.transpose();  // MuJoCo's triangles vs bilinear
  }
}

// From where the robot stands, the lidar on its front sees past its body
// and legs: most rays reach the ground.
TEST(HeightScanner, FromTheRobotsOwnPoseItsBodyAndLegsHideFewRays) {
  Simulator sim(test::bruce(), TerrainSpec{}, test::simOptions("realistic"));
  plant::JointVector standing;  // the nominal stance: IK of each leg's nominal foothold
  for (int i = 0; i < model::kNumLegs; ++i) {
    const auto& leg = test::bruce().legs[static_cast<std::size_t>(i)];
    standing.segment<3>(3 * i) = model::inverseKinematics(leg, leg.nominal_foothold).q;
  }
  sim.reset(standing);
  mj_forward(sim.model(), sim.data());
  const mjtNum* q = sim.data()->qpos;
  HeightScanSpec spec = shippedScanner();
  spec.latency = 0.0;
  HeightScanner scanner(spec, 1);
  ASSERT_TRUE(scanner.tick(sim.model(), sim.data(), 0.0, Eigen::Vector3d(q[0], q[1], q[2]),
                           Eigen::Quaterniond(q[3], q[4], q[5], q[6])));
  EXPECT_GT(scanner.output().count, static_cast<int>(0.8 * spec.rows * spec.columns));
}

TEST(HeightScanner, TheMapHoldsTheGroundsHeightWhereScannedAndNothingElsewhere) {
  Simulator sim(test::bruce(), rocks(), test::simOptions());
  mj_forward(sim.model(), sim.data());
  HeightScanSpec spec = shippedScanner();
  spec.range_noise = spec.dropout = spec.latency = 0.0;
  HeightScanner scanner(spec, 1);
  const control::ElevationMapParams params{test::controllerConfig().perception.resolution};
  control::ElevationMapData map;
  const Eigen::Quaterniond level = Eigen::Quaterniond::Identity();
  // Walking along x at 0.3 m/s, a scan every 1/rate s.
  double t = 0.0, x = 2.0;
  while (x < 3.0) {
    const Eigen::Vector3d body(x, 0.0, 0.45);
    if (scanner.tick(sim.model(), sim.data(), t, body, level))
      control::updateElevationMap(params, map, scanner.output(), body, level);
    t += 1.0 / spec.rate;
    x += 0.3 / spec.rate;
  }
  std::vector<double> errors;
  int unknown_behind = 0, known_behind = 0;
  for (double cx = 1.0; cx < 4.0; cx += params.resolution) {
    for (double cy = -0.5; cy < 0.5; cy += params.resolution) {
      const double mx = (std::floor(cx / params.resolution) + 0.5) * params.resolution;
      const double my = (std::floor(cy / params.resolution) + 0.5) * params.resolution;
      double h = 0.0;
      const bool known = control::elevationAt(params, map, mx, my, h);
      if (mx < 2.0 + spec.near - 0.1) (known ? known_behind : unknown_behind) += 1;
      if (known) errors.push_back(std::abs(h - sim.groundHeight(mx, my)));
    }
  }
  ASSERT_GT(errors.size(), 200u);
  std::sort(errors.begin(), errors.end());
  // A cell's mean over its hits against the ground at its centre: the rocks'
  // slope across half a cell is the whole difference.
  EXPECT_LT(errors[errors.size() * 95 / 100], 0.02);
  EXPECT_LT(errors.back(), 0.04);
  EXPECT_EQ(known_behind, 0);  // never scanned
  EXPECT_GT(unknown_behind, 0);
}

TEST(HeightScanner, TheShippedNoiseAndDropoutsAreThoseOfItsSpec) {
  Simulator sim(test::bruce(), TerrainSpec{}, test::simOptions());
  mj_forward(sim.model(), sim.data());
  const HeightScanSpec spec = shippedScanner();
  HeightScanner scanner(spec, 7);
  const Eigen::Vector3d body(3.0, 0.0, 0.45);
  double sum2 = 0.0;
  double points = 0, rays = 0;
  for (int k = 0; k < 2000; ++k) {
    const double t = k * 0.00125;
    if (!scanner.tick(sim.model(), sim.data(), t, body, Eigen::Quaterniond::Identity())) continue;
    const plant::HeightScan& s = scanner.output();
    EXPECT_NEAR(t - s.stamp, spec.latency, 0.0013);
    rays += static_cast<double>(spec.rows * spec.columns);
    for (int i = 0; i < s.count; ++i) {
      const double z = (body + s.points[static_cast<std::size_t>(i)].cast<double>()).z();
      sum2 += z * z;  // flat ground at 0: the range error seen vertically
      ++points;
    }
  }
  ASSERT_GT(rays, 0);
  EXPECT_NEAR(1.0 - points / rays, spec.dropout, 0.02);
  // The rays come in at a slant: the vertical error is the range error
  // times the sine of the ray's angle below the horizontal (≤ 1).
  EXPECT_LT(std::sqrt(sum2 / points), spec.range_noise * 1.05);
  EXPECT_GT(std::sqrt(sum2 / points), spec.range_noise * 0.3);
}

}  // namespace
}  // namespace leggo::sim
