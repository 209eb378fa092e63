// Numbers that pass a range check as if they were something (issue 37,
// case 4): 1e-320 was accepted wherever 0 was refused (53 keys), a quoted
// "800" and hex 0x10 were read as numbers, and files that each load alone
// disagreed (a 30 kg payload on a robot rated for 5, a joint both limp and
// locked). Checked here on every numeric key of the shipped files, by
// walking the YAML independently of the loaders: if a key refuses 0, it
// must refuse 1e-300 too; every key refuses a denormal; and the cross-file
// cases are refused naming the key.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include "bruce.hpp"
#include "leggo/config/config_error.hpp"
#include "leggo/config/controller_loader.hpp"
#include "leggo/config/gait_loader.hpp"
#include "leggo/config/robot_loader.hpp"
#include "leggo/config/yaml_section.hpp"
#include "leggo/sim/plant_loader.hpp"
#include "leggo/experiment/scenario.hpp"

namespace leggo::config {
namespace {

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Every plain numeric scalar of a YAML tree, as the chain of map keys and
// sequence indices that reaches it.
using Step = std::variant<std::string, std::size_t>;
void numericLeaves(const YAML::Node& node, std::vector<Step>& at, std::vector<std::vector<Step>>& out) {
  if (node.IsMap()) {
    for (const auto& kv : node) {
      at.push_back(kv.first.Scalar());
      numericLeaves(kv.second, at, out);
      at.pop_back();
    }
  } else if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) {
      at.push_back(i);
      numericLeaves(node[i], at, out);
      at.pop_back();
    }
  } else if (node.IsScalar() && node.Tag() == "?") {
    char* end = nullptr;
    const std::string& s = node.Scalar();
    std::strtod(s.c_str(), &end);
    if (!s.empty() && end == s.c_str() + s.size()) out.push_back(at);
  }
}

std::string show(const std::vector<Step>& at) {
  std::string s;
  for (const Step& step : at) {
    if (const auto* k = std::get_if<std::string>(&step)) {
      s += (s.empty() ? "" : ".") + *k;
    } else {
      s += "[" + std::to_string(std::get<std::size_t>(step)) + "]";
    }
  }
  return s;
}

// `text` with the scalar at `at` replaced by `value` (re-emitted: comments go, meaning stays).
std::string withValue(const std::string& text, const std::vector<Step>& at, const std::string& value) {
  YAML::Node root = YAML::Load(text);
  std::function<void(YAML::Node, std::size_t)> set = [&](YAML::Node node, std::size_t k) {
    YAML::Node child = std::holds_alternative<std::string>(at[k]) ? node[std::get<std::string>(at[k])]
                                                                  : node[std::get<std::size_t>(at[k])];
    if (k + 1 == at.size()) {
      child = value;
    } else {
      set(child, k + 1);
    }
  };
  set(root, 0);
  YAML::Emitter e;
  e << root;
  return e.c_str();
}

using Loader = std::function<void(const std::string& text)>;

struct Refusal {
  bool refused = false;
  std::string what;
};
Refusal tryLoad(const Loader& load, const std::string& text) {
  try {
    load(text);
    return {};
  } catch (const ConfigError& e) {
    return {true, e.what()};
  }
}

// The two rules, on every numeric key of one file.
void checkEveryNumber(const std::string& name, const std::string& text, const Loader& load) {
  ASSERT_FALSE(tryLoad(load, text).refused) << name << " as shipped: " << tryLoad(load, text).what;
  std::vector<Step> at;
  std::vector<std::vector<Step>> leaves;
  numericLeaves(YAML::Load(text), at, leaves);
  ASSERT_GT(leaves.size(), 3u) << name;
  int zero_refused = 0;
  for (const auto& leaf : leaves) {
    SCOPED_TRACE(name + ": " + show(leaf));
    const Refusal denormal = tryLoad(load, withValue(text, leaf, "1e-320"));
    EXPECT_TRUE(denormal.refused) << "a denormal was accepted";
    if (denormal.refused) {
      const bool said = denormal.what.find("denormal") != std::string::npos ||
                        denormal.what.find("not a whole number") != std::string::npos;  // a count's key
      EXPECT_TRUE(said) << denormal.what;
    }
    if (!tryLoad(load, withValue(text, leaf, "0")).refused) continue;
    ++zero_refused;
    const Refusal tiny = tryLoad(load, withValue(text, leaf, "1e-300"));
    EXPECT_TRUE(tiny.refused) << "0 is refused here, but 1e-300 is accepted as if it were something";
  }
  EXPECT_GT(zero_refused, 0) << name << ": no key refuses 0, so the second rule was never tried";
}

const std::string kScenarioPath = test::sourcePath("scenarios/qualification_course.yaml");

// A scenario with every optional numeric key the loader reads, beside the shipped course.
std::string everyScenarioKey() {
  return R"(name: every_key
robot: ../config/robots/bruce.yaml
controller: ../config/controller.yaml
gaits: ../config/gaits.yaml
terrain:
  type: course
  friction: 0.8
  rock_height: 0.05
  rock_density: 3.0
  dirt_height: 0.03
  grass_softness: 0.05
  grass_depth: 0.05
  width: 6.0
  start_pad: 2.0
  segments:
    - {surface: rock, length: 8}
    - {surface: grass, length: 8}
  features:
    - {type: ramp, at: 3.0, length: 2.0, angle: 5}
    - {type: ramp, at: 5.0, length: 2.0, angle: -5}
    - {type: step, at: 7.0, height: 0.05}
    - {type: step, at: 7.5, height: -0.05}
    - {type: box, at: 9.0, y: 1.0, size: [0.2, 0.2, 0.1]}
gait: tripod
step_frequency: 1.0
command:
  - {t: 0.0, vx: 0.3}
  - {t: 2.0, vx: 0.3, vy: 0.1, wz: 0.1}
duration: 30
distance: 10
seed: 3
payload: {mass: 2.0, position: [0.01, 0.0, 0.05], known: false}
pushes:
  - {t: 5.0, duration: 0.2, force: [0, 100, 0]}
faults:
  - {t: 10.0, duration: 2.0, type: weak, leg: FL, joint: femur, fraction: 0.3}
  - {t: 10.0, type: encoder_noise, leg: FL, joint: femur, noise: 0.01}
  - {t: 12.0, type: torque_bias, leg: MR, joint: tibia, bias: 3.0}
noise:
  joint_position: 0.001
  joint_velocity: 0.01
  joint_torque: 0.5
  imu_orientation: 0.002
  imu_gyro: 0.001
  imu_accel: 0.05
  imu_gyro_bias: 0.0005
  imu_accel_bias: 0.01
fall: {height: 0.2, tilt: 0.8}
)";
}

TEST(HostileNumbers, NoKeyTakesADenormalAndNoneThatRefusesZeroTakesATinyNumber) {
  checkEveryNumber("controller.yaml", readFile(test::sourcePath("config/controller.yaml")),
                   [](const std::string& t) { (void)loadControllerFromString(t, "controller.yaml"); });
  checkEveryNumber("bruce.yaml", readFile(test::sourcePath("config/robots/bruce.yaml")),
                   [](const std::string& t) { (void)loadRobotFromString(t, "bruce.yaml"); });
  checkEveryNumber("gaits.yaml", readFile(test::sourcePath("config/gaits.yaml")),
                   [](const std::string& t) { (void)loadGaitsFromString(t, "gaits.yaml"); });
  for (const char* plant : {"config/plants/realistic.yaml", "config/plants/ideal.yaml"}) {
    checkEveryNumber(plant, readFile(test::sourcePath(plant)),
                     [](const std::string& t) { (void)sim::loadPlantProfileFromString(t, "plant.yaml"); });
  }
  checkEveryNumber("every scenario key", everyScenarioKey(),
                   [](const std::string& t) { (void)experiment::loadScenarioFromString(t, kScenarioPath); });
}

double numberOf(const std::string& yaml_value) {
  Section s = Section::parseString("x: " + yaml_value + "\n", "n.yaml");
  return s.number("x", {-1e9, 1e9}, "", "a number");
}

std::string refusalOf(const std::function<void()>& read) {
  try {
    read();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(HostileNumbers, NumbersArePlainDecimalYamlNumbers) {
  for (const char* good : {"800", "-0.5", ".5", "5.", "1.0e-4", "1E3", "+2", "0", "-0"}) {
    EXPECT_NO_THROW(numberOf(good)) << good;
  }
  EXPECT_DOUBLE_EQ(numberOf("1.0e-4"), 1e-4);
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"\"800\"", "without quotes"}, {"'0.5'", "without quotes"}, {"!!str 800", "without quotes"},
      {"0x10", "no hex, octal"},     {"1_000", "not a decimal"},  {"1e-320", "denormal"},
      {"-4.9e-324", "denormal"},     {"1e-400", "denormal"},      {".inf", "got inf"},
      {"1e400", "got inf"},          {"0.5.1", "not a decimal"},  {"e5", "not a decimal"},
      {"-0x2", "no hex, octal"}};
  for (const auto& [value, hint] : bad) {
    const std::string what = refusalOf([&] { numberOf(value); });
    EXPECT_NE(what.find(hint), std::string::npos) << value << ": " << what;
    if (value == "0.5.1") {
      EXPECT_EQ(what.find("hex"), std::string::npos) << "no radix hint for " << value;
    }
    EXPECT_NE(what.find("n.yaml:1"), std::string::npos) << value << ": " << what;
  }
  // Whole numbers: decimal digits, no leading zero (yaml-cpp read 010 as 8).
  for (const char* whole_bad : {"010", "0x10", "\"5\"", "1e3"}) {
    Section s = Section::parseString(std::string("n: ") + whole_bad + "\n", "w.yaml");
    EXPECT_THROW(s.integer("n", 0, 100, "", "a count"), ConfigError) << whole_bad;
  }
  // In lists and vectors too.
  Section v = Section::parseString("v: [1, \"2\", 3]\nl: [1, 1e-320]\n", "v.yaml");
  EXPECT_NE(refusalOf([&] { v.vector3("v", {-10, 10}, "m", "a vector"); }).find("without quotes"), std::string::npos);
  EXPECT_NE(refusalOf([&] { v.numbers("l", {-10, 10}, "m", "a list"); }).find("denormal"), std::string::npos);
  // Booleans are not quoted either.
  Section b = Section::parseString("react: \"true\"\n", "b.yaml");
  EXPECT_NE(refusalOf([&] { b.boolean("react", "a switch"); }).find("without quotes"), std::string::npos);
}

std::string shippedWith(const std::string& path, const std::string& from, const std::string& to) {
  std::string text = readFile(test::sourcePath(path));
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// The reproducers of the issue, each by the key a user would look for.
TEST(HostileNumbers, TheIssuesCasesAreRefusedNamingTheKey) {
  const auto controller = [](const std::string& from, const std::string& to) {
    return refusalOf([&] { loadControllerFromString(shippedWith("config/controller.yaml", from, to), "c.yaml"); });
  };
  EXPECT_NE(controller("linear_acceleration: 1.0", "linear_acceleration: 1e-320").find("locomotion.linear_acceleration"),
            std::string::npos);
  EXPECT_NE(controller("linear_acceleration: 1.0", "linear_acceleration: 1e-9").find("[0.01, 100]"), std::string::npos);
  EXPECT_NE(controller("update_interval: 0.1", "update_interval: 0").find("track_hold.update_interval"),
            std::string::npos);
  EXPECT_NE(controller("control_rate: 800", "control_rate: \"800\"").find("without quotes"), std::string::npos);
  EXPECT_NE(controller("latency_ticks: 2", "latency_ticks: 0x2").find("leg_health.latency_ticks"), std::string::npos);
  const std::string damping = refusalOf([] {
    sim::loadPlantProfileFromString(shippedWith("config/plants/realistic.yaml", "damping: 5.0", "damping: 0"), "p.yaml");
  });
  EXPECT_NE(damping.find("drive_watchdog.damping"), std::string::npos) << damping;
  const std::string body = refusalOf([] {
    // Six legs of 1.5 kg and 1e-7 kg left for the body.
    std::string text = shippedWith("config/robots/bruce.yaml", "with_battery: 50.5", "with_battery: 9.0000001");
    text.replace(text.find("without_battery: 47.18"), 22, "without_battery: 9.0");
    loadRobotFromString(text, "r.yaml");
  });
  EXPECT_NE(body.find("for the body, which needs at least 0.1 kg"), std::string::npos) << body;

  const auto scenario = [](const std::string& extra) {
    return refusalOf([&] {
      const std::string text = readFile(kScenarioPath) + extra;
      const experiment::Scenario s = experiment::loadScenarioFromString(text, kScenarioPath);
      (void)experiment::loadScenarioSetup(s);
    });
  };
  EXPECT_NE(scenario("fall: {tilt: 1e-320}\n").find("fall.tilt"), std::string::npos);
  EXPECT_NE(scenario("fall: {tilt: 1e-9}\n").find("[0.05, 3.2]"), std::string::npos);
  const std::string payload = scenario("payload: 30\n");
  EXPECT_NE(payload.find("payload_max is 5 kg"), std::string::npos) << payload;
  EXPECT_NE(payload.find("key 'payload'"), std::string::npos) << payload;
  EXPECT_EQ(scenario("payload: 5\n"), "") << "the robot's own payload_max is allowed";
  const std::string both = scenario(
      "faults:\n  - {t: 5, type: limp, leg: FL, joint: femur}\n  - {t: 6, type: locked, leg: FL, joint: femur}\n");
  EXPECT_NE(both.find("faults[1].type"), std::string::npos) << both;
  EXPECT_NE(both.find("same drive (FL femur) as faults[0] (limp)"), std::string::npos) << both;
  // One after the other, or on different joints or parts: allowed.
  EXPECT_EQ(scenario("faults:\n  - {t: 5, duration: 1, type: limp, leg: FL, joint: femur}\n"
                     "  - {t: 6, type: locked, leg: FL, joint: femur}\n"
                     "  - {t: 5, type: encoder_frozen, leg: FL, joint: femur}\n"
                     "  - {t: 5, type: limp, leg: FR, joint: femur}\n"),
            "");
  const std::string empty = refusalOf([] {
    std::string text = readFile(kScenarioPath);
    const auto at = text.find("  segments:");
    ASSERT_NE(at, std::string::npos);
    text = text.substr(0, at) + "  segments: []\n" + text.substr(text.find("gait:", at));
    (void)experiment::loadScenarioFromString(text, kScenarioPath);
  });
  EXPECT_NE(empty.find("terrain.segments"), std::string::npos) << empty;
  EXPECT_NE(empty.find("empty list"), std::string::npos) << empty;
}

}  // namespace
}  // namespace leggo::config
