// Ramps, steps, stairs, boxes, a side slope and a field of blocks: the ground the simulator reports
// (groundHeight, used for the start pose and falls) against the surfaces
// MuJoCo collides with, found by casting rays straight down at them; and the
// scenario keys' validation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "bruce.hpp"
#include "leggo/config/config_error.hpp"
#include "leggo/experiment/scenario.hpp"
#include "leggo/sim/simulator.hpp"
#include "sim_fixtures.hpp"

namespace leggo::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TerrainSpec featureTerrain() {
  TerrainSpec t;
  t.type = "flat";
  t.length = 20.0;
  t.start_pad = 1.5;
  TerrainFeature up;
  up.kind = FeatureKind::Ramp;
  up.at = 2.0;
  up.length = 2.0;
  up.angle = 20 * kDeg;
  TerrainFeature down = up;
  down.at = 5.0;
  down.angle = -20 * kDeg;
  TerrainFeature step;
  step.kind = FeatureKind::Step;
  step.at = 8.0;
  step.height = -0.12;
  TerrainFeature stairs;
  stairs.kind = FeatureKind::Stairs;
  stairs.at = 10.0;
  stairs.rise = 0.05;
  stairs.run = 0.4;
  stairs.count = 4;
  TerrainFeature box;
  box.kind = FeatureKind::Box;
  box.at = 14.0;
  box.y = 0.5;
  box.size = Eigen::Vector3d(0.3, 0.4, 0.15);
  t.features = {up, down, step, stairs, box};
  return t;
}

TEST(TerrainFeatures, TheProfileIsCumulativeAndContinuousOnRamps) {
  const TerrainSpec t = featureTerrain();
  const auto profile = groundProfile(t.features, t.profileBegin(), t.profileEnd());
  auto level = [&](double x) { return featureHeight(t.features, profile, t.width, x, 0.0); };
  EXPECT_EQ(level(1.0), 0.0);
  EXPECT_NEAR(level(3.0), std::tan(20 * kDeg), 1e-12);
  EXPECT_NEAR(level(4.5), 2 * std::tan(20 * kDeg), 1e-12);  // plateau
  EXPECT_NEAR(level(7.0), 0.0, 1e-12);                      // back down
  EXPECT_NEAR(level(9.0), -0.12, 1e-12);                    // stepped down
  EXPECT_NEAR(level(10.1), -0.07, 1e-12);                   // first stair
  EXPECT_NEAR(level(11.7), 0.08, 1e-12);                    // fourth
  EXPECT_NEAR(featureHeight(t.features, profile, t.width, 14.0, 0.5), 0.08 + 0.15, 1e-12);  // on the box
}

TEST(TerrainFeatures, GroundHeightIsWhereMuJoCosRaysHitTheSurface) {
  const TerrainSpec t = featureTerrain();
  const SimOptions o = test::simOptions();
  Simulator sim(test::bruce(), t, o);
  mj_forward(sim.model(), sim.data());
  const int robot_body = mj_name2id(sim.model(), mjOBJ_BODY, "body");
  int checked = 0;
  // Along two lines clear of the robot (it stands at the origin), every 7 cm,
  // except within 2 mm of a riser, where a vertical ray may graze the edge.
  for (double y : {1.2, 0.5}) {
    for (double x = 1.0; x < 18.0; x += 0.07) {
      bool near_edge = false;
      for (double edge : {8.0, 10.0, 10.4, 10.8, 11.2, 13.85, 14.15}) near_edge |= std::abs(x - edge) < 2e-3;
      if (near_edge) continue;
      const mjtNum from[3] = {x, y, 5.0}, down[3] = {0.0, 0.0, -1.0};
      int geom = -1;
      const mjtNum dist = mj_ray(sim.model(), sim.data(), from, down, nullptr, 1, robot_body, &geom);
      ASSERT_GE(dist, 0.0) << x;
      EXPECT_NEAR(5.0 - dist, sim.groundHeight(x, y), 1e-6) << "x " << x << " y " << y;
      ++checked;
    }
  }
  EXPECT_GT(checked, 450);
}

// On a heightfield terrain the profile is baked into the field (rocks ride
// on the ramp); MuJoCo's triangles and the bilinear sampler agree to
// millimetres, as for rocks alone (test_sim_model).
TEST(TerrainFeatures, RampsAndStepsOnRockGroundAreWhereMuJoCosRaysHitIt) {
  TerrainSpec t = featureTerrain();
  t.type = "rough";
  t.rock_height = 0.05;
  const SimOptions o = test::simOptions();
  Simulator sim(test::bruce(), t, o);
  mj_forward(sim.model(), sim.data());
  const auto profile = groundProfile(t.features, t.profileBegin(), t.profileEnd());
  int hits = 0;
  double sum_error = 0.0;
  for (double x = 1.6; x < 18.0; x += 0.0537) {
    bool near_edge = false;
    for (double edge : {8.0, 10.0, 10.4, 10.8, 11.2, 13.85, 14.15}) near_edge |= std::abs(x - edge) < 0.05;
    if (near_edge) continue;  // a riser is a 4 cm slope in a field of 4 cm cells
    const double y = 1.3;
    const mjtNum from[3] = {x, y, 5.0}, down[3] = {0.0, 0.0, -1.0};
    int geom = -1;
    const mjtNum dist = mj_ray(sim.model(), sim.data(), from, down, nullptr, 1, -1, &geom);
    ASSERT_GE(dist, 0.0) << x;
    const double ground = sim.groundHeight(x, y);
    EXPECT_NEAR(5.0 - dist, ground, 6e-3) << "x " << x;
    // Rocks only add, but a ramp's kink that falls inside a 4 cm cell is cut
    // by the interpolation (by at most a quarter cell × tan 20° ≈ 4 mm).
    EXPECT_GE(ground, profileLevel(profile, x) - 4e-3) << "x " << x;
    sum_error += std::abs(5.0 - dist - ground);
    ++hits;
  }
  EXPECT_GT(hits, 250);
  EXPECT_LT(sum_error / hits, 1.5e-3);
}

// A side slope: the ground beyond the start pad tilted about x, the tilt
// growing over the onset. Held against the closed form, computed here, at
// MuJoCo's rays, and the simulator's groundHeight against both.
TEST(TerrainFeatures, ASideSlopeIsTiltedAboutXWhereMuJoCosRaysHitIt) {
  TerrainSpec t;
  t.type = "flat";
  t.length = 8.0;
  t.width = 4.0;
  t.side_slope = 10 * kDeg;
  Simulator sim(test::bruce(), t, test::simOptions());
  mj_forward(sim.model(), sim.data());
  const int robot_body = mj_name2id(sim.model(), mjOBJ_BODY, "body");
  int hits = 0;
  for (double x = -0.5; x < 9.0; x += 0.173) {
    for (double y : {-1.7, -0.9, -0.35, 0.35, 0.9, 1.7}) {
      // On the pad flat; then a ramp of the tilt over the onset's metre.
      const double share = std::clamp((x - t.start_pad) / 1.0, 0.0, 1.0);
      const double expected = y * std::tan(10 * kDeg) * share;
      const mjtNum from[3] = {x, y, 5.0}, down[3] = {0.0, 0.0, -1.0};
      int geom = -1;
      const mjtNum dist = mj_ray(sim.model(), sim.data(), from, down, nullptr, 1, robot_body, &geom);
      ASSERT_GE(dist, 0.0) << x << " " << y;
      // Within a 4 cm cell a plane is exact for both MuJoCo's triangles and
      // the bilinear sampler; the onset's twist bends it by well under 1 mm.
      EXPECT_NEAR(5.0 - dist, expected, 1e-3) << "x " << x << " y " << y;
      EXPECT_NEAR(sim.groundHeight(x, y), expected, 1e-3) << "x " << x << " y " << y;
      ++hits;
    }
  }
  EXPECT_GT(hits, 300);
}

// A field of blocks: flat-topped, every one the tallest rock's height, so a
// ray away from their edges lands on the floor or on a top; both are found.
TEST(TerrainFeatures, BlocksAreFlatToppedAndAllAsTallAsTheTallestRock) {
  TerrainSpec t;
  t.type = "rough";
  t.length = 10.0;
  t.rock_shape = RockShape::Block;
  t.rock_height = 0.15;
  t.rock_density = 1.0;
  t.dirt_height = 0.0;
  Simulator sim(test::bruce(), t, test::simOptions());
  mj_forward(sim.model(), sim.data());
  int floor = 0, top = 0;
  for (double x = t.start_pad + 0.2; x < t.start_pad + t.length; x += 0.0311) {
    for (double y = -1.5; y <= 1.5; y += 0.1) {
      // A point whose four nearest neighbours 6 cm off agree is clear of an edge.
      const double here = sim.groundHeight(x, y);
      bool level = true;
      for (const auto& d : {Eigen::Vector2d(0.06, 0), Eigen::Vector2d(-0.06, 0), Eigen::Vector2d(0, 0.06),
                            Eigen::Vector2d(0, -0.06)}) {
        level &= std::abs(sim.groundHeight(x + d.x(), y + d.y()) - here) < 1e-6;
      }
      if (!level) continue;
      const mjtNum from[3] = {x, y, 5.0}, down[3] = {0.0, 0.0, -1.0};
      int geom = -1;
      const mjtNum dist = mj_ray(sim.model(), sim.data(), from, down, nullptr, 1, -1, &geom);
      ASSERT_GE(dist, 0.0);
      const double z = 5.0 - dist;
      if (std::abs(z) < 1e-4) {
        ++floor;
      } else {
        EXPECT_NEAR(z, 0.15, 1e-4) << "x " << x << " y " << y;
        ++top;
      }
    }
  }
  EXPECT_GT(floor, 1000);
  EXPECT_GT(top, 100);
}

TEST(TerrainFeatures, TheRobotStartsOnTheGroundAndFeaturesAreValidated) {
  const std::string head =
      "name: f\nrobot: ../config/robots/bruce.yaml\ncontroller: ../config/controller.yaml\n"
      "gaits: ../config/gaits.yaml\ngait: tripod\nstep_frequency: 1.0\ncommand: [{t: 0}]\nduration: 1\n";
  auto load = [&](const std::string& terrain) {
    return experiment::loadScenarioFromString(head + "terrain:\n" + terrain, test::sourcePath("scenarios/f.yaml"));
  };
  const experiment::Scenario ok = load("  type: flat\n  features:\n    - {type: ramp, at: 2, length: 3, angle: 15}\n");
  ASSERT_EQ(ok.terrain.features.size(), 1u);
  EXPECT_NEAR(ok.terrain.features[0].angle, 15 * kDeg, 1e-12);
  const experiment::Scenario sloped = load("  type: rough\n  side_slope: -8\n  rock_shape: block\n");
  EXPECT_NEAR(sloped.terrain.side_slope, -8 * kDeg, 1e-12);
  EXPECT_EQ(sloped.terrain.rock_shape, RockShape::Block);
  struct Bad {
    const char* terrain;
    const char* key;
  };
  const Bad cases[] = {
      {"  type: grass\n  features:\n    - {type: step, at: 3, height: 0.1}\n", "terrain.features"},
      {"  type: course\n  segments: [{surface: rock, length: 5}, {surface: grass, length: 5}]\n  features:\n"
       "    - {type: ramp, at: 2, length: 2, angle: 10}\n",
       "terrain.features"},  // the grass would be left below the raised ground
      {"  type: flat\n  features:\n    - {type: ramp, at: 2, length: 3, angle: 40}\n", "terrain.features[0].angle"},
      {"  type: flat\n  features:\n    - {type: step, at: 1, height: 0.1}\n", "terrain.features[0].at"},  // on the pad
      {"  type: flat\n  features:\n    - {type: step, at: 3, height: 0.1}\n    - {type: step, at: 2, height: 0.1}\n",
       "terrain.features[1].at"},  // out of order
      {"  type: flat\n  features:\n    - {type: hole, at: 3}\n", "terrain.features[0].type"},
      {"  type: flat\n  length: 5\n  features:\n    - {type: stairs, at: 3, rise: 0.1, run: 1, count: 5}\n",
       "terrain.features[0].at"},  // beyond the terrain's end
      {"  type: grass\n  side_slope: 10\n", "terrain.side_slope"},  // a soft plane, not a field
      {"  type: flat\n  side_slope: 25\n", "terrain.side_slope"},   // out of range
      {"  type: flat\n  side_slope: 10\n  features:\n    - {type: box, at: 4, size: [0.3, 0.3, 0.1]}\n",
       "terrain.features[0].type"},  // a box stands on the level along x, not on the tilt
      {"  type: rough\n  rock_shape: cube\n", "terrain.rock_shape"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.terrain);
    try {
      load(c.terrain);
      ADD_FAILURE() << "accepted";
    } catch (const config::ConfigError& e) {
      EXPECT_EQ(e.key(), c.key) << e.what();
    }
  }
}

}  // namespace
}  // namespace leggo::sim
