// Checks of physics, not only syntax (issue 16): a gait's support computed
// from its intervals against the Gait Generator itself, ticked through two
// cycles; controller and gait files checked against the robot; files that
// are not single YAML documents of a sane size refused before reading;
// whole numbers that must be whole.
#include <gtest/gtest.h>

#include <utility>
#include <vector>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "config_fixtures.hpp"
#include "leggo/config/consistency.hpp"
#include "leggo/config/yaml_section.hpp"
#include "leggo/gait/gait_generator.hpp"
#include "leggo/gait/gait_support.hpp"

namespace leggo::config {
namespace {

namespace fs = std::filesystem;

// Feet down, tick by tick, as the running generator says (its signals, not
// the support intervals under test).
int fewestFeetWhileWalking(const gait::GaitSpec& spec) {
  gait::GaitGenerator g;
  const double f = 1.0, dt = 1.0 / 8000.0;
  g.start(spec, f);
  int fewest = model::kNumLegs;
  for (int k = 0; k < 16000; ++k) {
    g.advance(dt);
    int down = 0;
    for (int i = 0; i < model::kNumLegs; ++i) down += g.leg(i).signal == gait::Signal::Stance ? 1 : 0;
    if (k > 8000) fewest = std::min(fewest, down);  // after the first, start-up cycle
  }
  return fewest;
}

TEST(GaitSupport, MinimumSupportAgreesWithTheRunningGenerator) {
  for (const auto& spec : test::gaitTable().gaits) {
    SCOPED_TRACE(spec.name);
    EXPECT_EQ(gait::minimumSupport(spec), fewestFeetWhileWalking(spec));
  }
  gait::GaitSpec two = test::gaitNamed("tripod");
  two.duty_factor = 0.4;  // 2 or 3 feet down
  EXPECT_EQ(gait::minimumSupport(two), fewestFeetWhileWalking(two));
  EXPECT_EQ(gait::minimumSupport(two), 0);
}

TEST(GaitSupport, IntervalsCoverTheCycleOnce) {
  for (const auto& spec : test::gaitTable().gaits) {
    const auto intervals = gait::supportIntervals(spec);
    ASSERT_FALSE(intervals.empty());
    EXPECT_DOUBLE_EQ(intervals.front().from, 0.0);
    EXPECT_DOUBLE_EQ(intervals.back().to, 1.0);
    double covered = 0.0, feet = 0.0;
    for (const auto& s : intervals) {
      covered += s.to - s.from;
      feet += (s.to - s.from) * s.count;
    }
    EXPECT_NEAR(covered, 1.0, 1e-12);
    EXPECT_NEAR(feet, model::kNumLegs * spec.duty_factor, 1e-9) << spec.name;  // mean feet down = 6β
  }
}

TEST(GaitSupport, TheShippedGaitsHoldBruceUpAndALopsidedTripodDoesNot) {
  const auto& robot = test::bruce();
  std::array<Eigen::Vector2d, model::kNumLegs> feet;
  for (std::size_t i = 0; i < feet.size(); ++i) feet[i] = robot.legs[i].nominal_foothold.head<2>();
  for (const auto& spec : test::gaitTable().gaits) {
    EXPECT_GT(gait::staticStabilityMargin(spec, feet, Eigen::Vector2d::Zero()), 0.05) << spec.name;
  }
  // The tripod's triangles: FL–MR–RL (and its mirror), whose nearest edge
  // to the origin, distance by hand (|p × d| for an edge through p along d).
  auto lineDistance = [](const Eigen::Vector2d& p, const Eigen::Vector2d& q) {
    const Eigen::Vector2d d = (q - p).normalized();
    return std::abs(p.x() * d.y() - p.y() * d.x());
  };
  const Eigen::Vector2d fl = feet[0], rl = feet[2], mr = feet[4];
  const double by_hand = std::min({lineDistance(fl, mr), lineDistance(mr, rl), lineDistance(rl, fl)});
  EXPECT_NEAR(gait::staticStabilityMargin(test::gaitNamed("tripod"), feet, Eigen::Vector2d::Zero()), by_hand, 1e-9);
  // FL, MR, RR together (a diagonal line through the centre): the centre of
  // mass sits on an edge, so the robot would tip.
  gait::GaitSpec lopsided = test::gaitNamed("tripod");
  lopsided.offset = {0.0, 0.5, 0.5, 0.5, 0.0, 0.0};  // FL ML RL FR MR RR
  EXPECT_LT(gait::staticStabilityMargin(lopsided, feet, Eigen::Vector2d::Zero()), 1e-9);
}

TEST(Consistency, ShippedFilesAgree) {
  EXPECT_NO_THROW(checkConsistency(test::bruce(), test::gaitTable(), "gaits.yaml", test::controllerConfig(),
                                   test::sourcePath("config/controller.yaml")));
}

class ConsistencyFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    file_ = fs::temp_directory_path() / ("leggo_test_consistency_" + std::to_string(::getpid()) + ".yaml");
  }
  void TearDown() override { fs::remove(file_); }
  // The shipped controller with one line replaced, written to a file so the
  // error can name its line.
  ControllerConfig controllerWith(const std::string& from, const std::string& to) { return controllerWith({{from, to}}); }
  ControllerConfig controllerWith(const std::vector<std::pair<std::string, std::string>>& edits) {
    std::ifstream in(test::sourcePath("config/controller.yaml"));
    std::ostringstream read;
    read << in.rdbuf();
    std::string text = read.str();
    for (const auto& [from, to] : edits) {
      const auto at = text.find(from);
      EXPECT_NE(at, std::string::npos) << from;
      if (at != std::string::npos) text.replace(at, from.size(), to);
    }
    std::ofstream(file_) << text;
    return loadController(file_.string());
  }
  void expectRejected(const ControllerConfig& c, const std::string& key) {
    try {
      checkConsistency(test::bruce(), test::gaitTable(), "gaits.yaml", c, file_.string());
      ADD_FAILURE() << "accepted";
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.key(), key) << e.what();
      EXPECT_EQ(e.line(), lineOfKey(file_.string(), key)) << e.what();
      EXPECT_GT(e.line(), 0) << e.what();
    }
  }
  fs::path file_;
};

TEST_F(ConsistencyFiles, AnUnreachableStanceHeightIsRejected) {
  expectRejected(controllerWith("  swing_height: 0.1 ", "  stance_height: 3.0\n  swing_height: 0.1 "),
                 "locomotion.stance_height");
}

TEST_F(ConsistencyFiles, AnUnreachableSwingHeightIsRejected) {
  expectRejected(controllerWith({{"  swing_height: 0.1 ", "  swing_height: 1.0 "},
                                 {"  swing_height_max: 0.15 ", "  swing_height_max: 1.0 "}}),
                 "locomotion.swing_height");
}

// The climbing swings' ceiling is checked as the flat swing is: 0.25 m is
// out of Bruce's reach (leg_kinematics' IK at the stance height says so).
TEST_F(ConsistencyFiles, AnUnreachableClimbingApexIsRejected) {
  expectRejected(controllerWith("  swing_height_max: 0.15 ", "  swing_height_max: 0.25 "),
                 "terrain_adaptation.swing_height_max");
}

TEST_F(ConsistencyFiles, AClimbingApexBelowTheFlatSwingIsRefusedAtItsKey) {
  try {
    controllerWith("  swing_height_max: 0.15 ", "  swing_height_max: 0.05 ");
    ADD_FAILURE() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "terrain_adaptation.swing_height_max") << e.what();
    EXPECT_EQ(e.line(), lineOfKey(file_.string(), "terrain_adaptation.swing_height_max")) << e.what();
    EXPECT_NE(std::string(e.what()).find("locomotion.swing_height"), std::string::npos) << e.what();
  }
}

TEST_F(ConsistencyFiles, ControlRatesOutsideWhatADriveDoesAreRejected) {
  for (const char* rate : {"10 ", "10000 "}) {
    EXPECT_THROW(controllerWith("control_rate: 800 ", std::string("control_rate: ") + rate), ConfigError) << rate;
  }
}

class SectionFiles : public ConsistencyFiles {};

TEST_F(SectionFiles, OnlyRegularFilesOfASaneSizeAreRead) {
  for (const char* path : {"/dev/zero", "/dev/null"}) {
    try {
      Section::parseFile(path);
      ADD_FAILURE() << path;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("not a regular file"), std::string::npos) << e.what();
    }
  }
  ASSERT_EQ(::mkfifo(file_.c_str(), 0600), 0);
  EXPECT_THROW(Section::parseFile(file_.string()), ConfigError);  // would block if opened
  fs::remove(file_);
  {
    std::ofstream big(file_);
    big << "a: '" << std::string(kMaxFileBytes, 'x') << "'\n";
  }
  EXPECT_THROW(Section::parseFile(file_.string()), ConfigError);
  EXPECT_THROW(Section::parseFile(fs::temp_directory_path().string()), ConfigError);
}

TEST(Section, ASecondDocumentIsAnError) {
  try {
    Section::parseString("a: 1\n---\nb: 2\n", "two.yaml");
    ADD_FAILURE() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.line(), 2) << e.what();  // the marker itself
  }
  EXPECT_NO_THROW(Section::parseString("---\na: 1\n", "one.yaml"));  // a leading marker is one document
}

// Found by fuzz_controller: yaml-cpp 0.7's LoadAll never returns on this
// input (a NUL byte and a stray '}'); the loader must answer at once.
TEST(Section, TheInputThatHungYamlLoadAllIsAnswered) {
  const std::string path = test::sourcePath("fuzz/corpus/controller/loadall_hang.yaml");
  EXPECT_THROW(loadController(path), ConfigError);
}

TEST(Section, IntegersMustBeWhole) {
  for (const char* bad : {"1.5", "1e3", "-1", "4294967296", "x", "[1]"}) {
    Section s = Section::parseString(std::string("seed: ") + bad + "\n", "s.yaml");
    EXPECT_THROW(s.integer("seed", 0, 4294967295LL, "", "random seed"), ConfigError) << bad;
  }
  Section s = Section::parseString("seed: 42\n", "s.yaml");
  EXPECT_EQ(s.integer("seed", 0, 4294967295LL, "", "random seed"), 42);
}

TEST(Section, LineOfKeyFindsNestedKeys) {
  const std::string path = test::sourcePath("config/controller.yaml");
  std::ifstream in(path);
  std::string line;
  int n = 0, want = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.rfind("  swing_height:", 0) == 0) want = n;
  }
  EXPECT_EQ(lineOfKey(path, "locomotion.swing_height"), want);
  EXPECT_EQ(lineOfKey(path, "no_such_key"), 0);
}

}  // namespace
}  // namespace leggo::config
