// A scenario's controller_overrides and plant_overrides: the same
// parameters as a copy of the file with the line edited by hand (the
// independent reference here), errors at the scenario's key and line, and a
// dump that reads back the same.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "bruce.hpp"
#include "leggo/config/config_error.hpp"
#include "leggo/config/controller_loader.hpp"
#include "leggo/experiment/scenario.hpp"
#include "leggo/sim/plant_loader.hpp"

namespace leggo::experiment {
namespace {

std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// `text` with the first line that starts (after indentation) with `key:` given `value` instead.
std::string edited(std::string text, const std::string& key, const std::string& value) {
  const std::size_t at = text.find("\n  " + key + ":");
  EXPECT_NE(at, std::string::npos) << key;
  const std::size_t start = at + 3 + key.size() + 1;
  const std::size_t end = text.find_first_of("#\n", start);
  return text.replace(start, end - start, " " + value + " ");
}

const std::string kHead =
    "name: overrides\nrobot: config/robots/bruce.yaml\ncontroller: config/controller.yaml\ngaits: config/gaits.yaml\n"
    "terrain: {type: flat}\ngait: tripod\nstep_frequency: 1.0\ncommand: [{t: 0, vx: 0.3, vy: 0, wz: 0}]\nduration: 2\n";

Scenario load(const std::string& tail) { return loadScenarioFromString(kHead + tail, test::sourcePath("scenarios/o.yaml")); }

TEST(ScenarioOverrides, TheyGiveWhatAHandEditedCopyOfTheFileGives) {
  const Scenario s = load(
      "controller_overrides:\n  locomotion.swing_height: 0.15\n  terrain_adaptation: {walk_plane_share: 0}\n"
      "plant_overrides:\n  joint_friction:\n    coulomb: 3\n");
  ASSERT_EQ(s.controller_overrides.size(), 2u);
  EXPECT_EQ(s.controller_overrides[1].key, "terrain_adaptation.walk_plane_share");
  const ScenarioSetup setup = loadScenarioSetup(s);

  std::string controller = readAll(test::sourcePath("config/controller.yaml"));
  controller = edited(controller, "swing_height", "0.15");
  controller = edited(controller, "walk_plane_share", "0");
  const config::ControllerConfig by_hand = config::loadControllerFromString(controller, "edited.yaml");
  EXPECT_EQ(setup.params.locomotion.swing_height, by_hand.locomotion.swing_height);
  EXPECT_EQ(setup.params.locomotion.swing_height, 0.15);
  EXPECT_EQ(setup.params.locomotion.terrain.walk_plane_share, by_hand.locomotion.terrain.walk_plane_share);
  EXPECT_EQ(setup.params.locomotion.terrain.walk_plane_share, 0.0);
  EXPECT_EQ(setup.params.tip.impedance.kp, by_hand.tip.impedance.kp);  // what was not overridden is the file's

  const std::string plant = edited(readAll(sim::defaultPlantProfilePath()), "coulomb", "3");
  const sim::PlantProfile plant_by_hand = sim::loadPlantProfileFromString(plant, "edited.yaml");
  EXPECT_EQ(setup.sim.plant.joint_coulomb, plant_by_hand.joint_coulomb);
  EXPECT_EQ(setup.sim.plant.joint_coulomb, 3.0);
  EXPECT_EQ(setup.sim.plant.two_mass.reflected_mass, plant_by_hand.two_mass.reflected_mass);

  // Without overrides the shipped file's value (the reference above is not the default).
  const ScenarioSetup plain = loadScenarioSetup(load(""));
  EXPECT_NE(plain.params.locomotion.swing_height, 0.15);
}

TEST(ScenarioOverrides, ABadOverrideIsTheScenariosErrorAtItsKeyAndLine) {
  struct Case {
    std::string tail;
    int line;  // in the scenario: kHead is 9 lines
    std::string key, words;
  };
  const std::vector<Case> cases = {
      {"controller_overrides:\n  terrain_adaptation.walk_plane_share: 7\n", 11,
       "controller_overrides.terrain_adaptation.walk_plane_share", "in [0, 1], got 7"},
      {"controller_overrides:\n  locomotion.swng_height: 0.15\n", 11, "controller_overrides.locomotion.swng_height",
       "unknown key"},
      {"plant_overrides:\n  joint_frction.coulomb: 3\n", 11, "plant_overrides.joint_frction.coulomb",
       "has no section 'joint_frction'"},
      {"plant_overrides:\n  joint_friction.coulomb: '3'\n", 11, "plant_overrides.joint_friction.coulomb", "quoted"},
      {"plant_overrides:\n  joint_friction.coulomb: {}\n", 11, "plant_overrides.joint_friction.coulomb",
       "empty mapping"},
      {"controller_overrides:\n  locomotion: [{a: 1}]\n", 11, "controller_overrides.locomotion", "not mappings"},
      {"controller_overrides: 3\n", 10, "controller_overrides", "non-empty mapping"},
      {"controller_overrides:\n  locomotion.swing_height: 0.15\n  locomotion: {swing_height: 0.2}\n", 12,
       "controller_overrides.locomotion.swing_height", "set twice (line 11"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.tail);
    try {
      (void)loadScenarioSetup(load(c.tail));
      ADD_FAILURE() << "accepted";
    } catch (const config::ConfigError& e) {
      EXPECT_EQ(e.file(), test::sourcePath("scenarios/o.yaml")) << e.what();
      EXPECT_EQ(e.line(), c.line) << e.what();
      EXPECT_EQ(e.key(), c.key) << e.what();
      EXPECT_NE(std::string(e.what()).find(c.words), std::string::npos) << e.what();
    }
  }
}

TEST(ScenarioOverrides, TheResolvedScenarioReadsBackTheSameQuotedTextStayingText) {
  const Scenario s = load(
      "controller_overrides:\n  locomotion.swing_height: 0.15\n"
      "plant_overrides:\n  name: '800'\n  joint_friction.coulomb: 2.5\n");
  const Scenario again = loadScenarioFromString(scenarioYaml(s), test::sourcePath("scenarios/o.yaml"));
  ASSERT_EQ(again.controller_overrides.size(), 1u);
  ASSERT_EQ(again.plant_overrides.size(), 2u);
  EXPECT_EQ(again.controller_overrides[0].key, "locomotion.swing_height");
  EXPECT_EQ(again.controller_overrides[0].value, "0.15");
  EXPECT_EQ(again.plant_overrides[0].value, "'800'");
  EXPECT_EQ(loadScenarioSetup(again).sim.plant.name, "800");
  EXPECT_EQ(loadScenarioSetup(again).sim.plant.joint_coulomb, 2.5);
}

}  // namespace
}  // namespace leggo::experiment
