// A tunnel's walls along a path: where MuJoCo puts them (rays cast across
// the tunnel find them half its width either side of the centre line, bends
// included), the wall-contact truth (a robot standing in a tunnel narrower
// than its stance touches them, in a wide one it does not), and the scenario
// keys' validation.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "bruce.hpp"
#include "leggo/config/config_error.hpp"
#include "leggo/experiment/scenario.hpp"
#include "leggo/model/leg_kinematics.hpp"
#include "leggo/sim/simulator.hpp"
#include "sim_fixtures.hpp"

namespace leggo::sim {
namespace {

TerrainSpec bentTunnel(double tunnel_width) {
  TerrainSpec t;
  t.type = "tunnel";
  t.length = 20.0;
  t.width = 12.0;
  t.rock_height = 0.0;
  t.dirt_height = 0.0;
  t.tunnel_width = tunnel_width;
  t.wall_line = {{-2.0, 0.0}, {6.0, 0.0}, {10.0, 3.0}, {18.0, 3.0}};  // a 36.9° bend and back
  return t;
}

// The distance a ray across the tunnel, from the centre line at `from` in
// direction `dir`, travels to a wall (−1: none within 5 m).
double toWall(Simulator& sim, const Eigen::Vector2d& from, const Eigen::Vector2d& dir) {
  const mjtNum start[3] = {from.x(), from.y(), 0.5}, d[3] = {dir.x(), dir.y(), 0.0};
  int geom = -1;
  const int robot_body = mj_name2id(sim.model(), mjOBJ_BODY, "body");
  const mjtNum dist = mj_ray(sim.model(), sim.data(), start, d, nullptr, 1, robot_body, &geom);
  if (dist < 0.0 || dist > 5.0) return -1.0;
  const char* name = mj_id2name(sim.model(), mjOBJ_GEOM, geom);
  return name != nullptr && std::string(name).starts_with("tunnel_wall") ? dist : -1.0;
}

TEST(TunnelWalls, StandHalfTheTunnelsWidthEitherSideOfItsLineBendsIncluded) {
  Simulator sim(test::bruce(), bentTunnel(3.0), test::simOptions());
  mj_forward(sim.model(), sim.data());
  const auto& line = bentTunnel(3.0).wall_line;
  int checked = 0;
  for (std::size_t i = 1; i + 1 < line.size(); ++i) {
    const Eigen::Vector2d d = (line[i + 1] - line[i]).normalized(), left(-d.y(), d.x());
    // Along each segment, clear of its ends (the mitres), both sides.
    for (double f = 0.15; f < 0.9; f += 0.1) {
      const Eigen::Vector2d at = line[i] + f * (line[i + 1] - line[i]);
      EXPECT_NEAR(toWall(sim, at, left), 1.5, 1e-6) << at.transpose();
      EXPECT_NEAR(toWall(sim, at, -left), 1.5, 1e-6) << at.transpose();
      checked += 2;
    }
  }
  EXPECT_GE(checked, 28);
}

plant::JointVector nominalStance() {
  plant::JointVector q;
  for (int i = 0; i < model::kNumLegs; ++i) {
    const auto& leg = test::bruce().legs[static_cast<std::size_t>(i)];
    q.segment<3>(3 * i) = model::inverseKinematics(leg, leg.nominal_foothold).q;
  }
  return q;
}

TEST(TunnelWalls, TheRobotTouchingThemIsSeenFromMuJoCosContacts) {
  // The nominal stance is over a metre across: a 0.8 m tunnel pinches it,
  // a 3 m one leaves it clear.
  for (double width : {0.8, 3.0}) {
    SCOPED_TRACE(width);
    Simulator sim(test::bruce(), bentTunnel(width), test::simOptions());
    sim.reset(nominalStance());
    mj_forward(sim.model(), sim.data());
    EXPECT_EQ(sim.truth().wall_contact, width < 1.0);
  }
}

TEST(TunnelWalls, ScenarioKeysAreValidated) {
  const std::string head =
      "name: f\nrobot: ../config/robots/bruce.yaml\ncontroller: ../config/controller.yaml\n"
      "gaits: ../config/gaits.yaml\ngait: tripod\nstep_frequency: 1.0\nduration: 1\n";
  const std::string path = "path: {speed: 0.3, goal_tolerance: 0.2, points: [{x: 0, y: 0}, {x: 5, y: 0}, {x: 9, y: 2}]}\n";
  auto load = [&](const std::string& body) {
    return experiment::loadScenarioFromString(head + body, test::sourcePath("scenarios/f.yaml"));
  };
  const experiment::Scenario ok = load(path + "terrain: {type: tunnel, length: 10, width: 8, tunnel_width: 2.5}\n");
  EXPECT_EQ(ok.terrain.tunnel_width, 2.5);
  ASSERT_EQ(ok.terrain.wall_line.size(), 5u);  // the path, 2 m before it and 1 m past it
  EXPECT_NEAR(ok.terrain.wall_line.front().x(), -2.0, 1e-12);
  struct Bad {
    std::string body;
    const char* key;
  };
  const Bad cases[] = {
      {path + "terrain: {type: tunnel, length: 10, width: 8}\n", "terrain.tunnel_width"},  // required with a path
      {"command: [{t: 0}]\nterrain: {type: tunnel, length: 10, width: 8, tunnel_width: 2}\n",
       "terrain.tunnel_width"},  // no path for the walls to follow
      {path + "terrain: {type: flat, length: 10, width: 8, tunnel_width: 2}\n", "terrain.tunnel_width"},
      {path + "terrain: {type: tunnel, length: 10, width: 4, tunnel_width: 2.5}\n", "path"},  // off the band
      {"path: {speed: 0.3, points: [{x: 0, y: 0}, {x: 5, y: 0}, {x: 1, y: 0.5}]}\n"
       "terrain: {type: tunnel, length: 10, width: 8, tunnel_width: 2.5}\n",
       "path"},  // turning back on itself
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.body);
    try {
      load(c.body);
      ADD_FAILURE() << "accepted";
    } catch (const config::ConfigError& e) {
      EXPECT_EQ(e.key(), c.key) << e.what();
    }
  }
}

}  // namespace
}  // namespace leggo::sim
