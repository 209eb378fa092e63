// The serve loop as a library (runtime/serve_loop.hpp): configured from the
// robot's files alone, its lifecycle on a scripted plant — ticks that answer,
// a silence that e-stops the robot once, the plant's return — and what
// deactivate() keeps. The plant here is a stub that holds the robot seated;
// the loop on a real driver is cli.hardware_boundary's.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "bruce.hpp"
#include "leggo/config/config_error.hpp"
#include "leggo/config/robot_setup.hpp"
#include "leggo/runtime/robot_state_machine.hpp"
#include "leggo/runtime/serve_loop.hpp"

namespace leggo::runtime {
namespace {

config::RobotFiles shippedFiles() {
  return {test::sourcePath("config/robots/bruce.yaml"), test::sourcePath("config/controller.yaml"),
          test::sourcePath("config/gaits.yaml"), "tripod", 0.0, std::nullopt, std::nullopt, "", {}};
}

// A plant that answers `answering` ticks, is silent for `silent`, then answers again.
class ScriptedPlant final : public ServePlant {
 public:
  ScriptedPlant(const model::RobotModel& robot, double sit_height, int answering, int silent)
      : answering_(answering), silent_(silent) {
    state_.q = sittingPosture(robot, sit_height);
  }
  const plant::PlantState* next() override {
    const int k = calls_++;
    if (k >= answering_ && k < answering_ + silent_) return nullptr;
    state_.time += 1.0 / 800.0;
    if (k % 8 == 0) state_.imu.stamp = state_.time;  // a 100 Hz IMU
    return &state_;
  }
  void apply(const plant::JointCommand& command) override {
    applied.push_back(command);
  }
  const char* silence() const override { return "scripted silence"; }
  void printSummary() const override {}

  std::vector<plant::JointCommand> applied;

 private:
  int answering_, silent_, calls_ = 0;
  plant::PlantState state_;
};

TEST(ServeLoop, RunsTheRobotFromItsFilesAndStopsItOnceWhenThePlantFallsSilent) {
  const config::RobotSetup setup = config::loadRobotSetup(shippedFiles());
  ScriptedPlant plant(setup.robot, setup.runtime.machine.sit_height, 40, 5);
  ServeLoop loop;
  EXPECT_FALSE(loop.configured());
  loop.configure(setup, {88, true});
  ASSERT_TRUE(loop.configured());
  EXPECT_FALSE(loop.active());
  EXPECT_DOUBLE_EQ(loop.robot().period(), 1.0 / setup.params.control_rate);
  loop.activate(plant);
  ASSERT_TRUE(loop.active());

  std::vector<TickReport> reports;
  for (int k = 0; k < 50; ++k) reports.push_back(loop.update());
  for (int k = 0; k < 40; ++k) {
    EXPECT_TRUE(reports[static_cast<std::size_t>(k)].controlled) << k;
    EXPECT_FALSE(reports[static_cast<std::size_t>(k)].estopped) << k;
  }
  EXPECT_EQ(loop.robot().machine().state() == RobotState::EStop, true);
  EXPECT_TRUE(reports[40].fell_silent);
  EXPECT_TRUE(reports[40].estopped);  // once
  for (int k = 41; k < 45; ++k) {
    EXPECT_FALSE(reports[static_cast<std::size_t>(k)].controlled) << k;
    EXPECT_FALSE(reports[static_cast<std::size_t>(k)].fell_silent) << k;
    EXPECT_FALSE(reports[static_cast<std::size_t>(k)].estopped) << k;
  }
  EXPECT_TRUE(reports[45].resumed);
  EXPECT_TRUE(reports[45].controlled);
  EXPECT_TRUE(loop.stopped());  // the e-stop holds after the plant's return
  EXPECT_STREQ(loop.robot().machine().stopReason(), "scripted silence");
  ASSERT_EQ(plant.applied.size(), 45u);  // every answered tick got a command, no silent one did
  for (const plant::JointCommand& c : plant.applied) EXPECT_TRUE(c.tau.allFinite());

  const ServeSummary s = loop.deactivate();
  EXPECT_FALSE(loop.active());
  EXPECT_NEAR(s.plant_time, 45.0 / 800.0, 1e-12);  // the last state's time
  EXPECT_EQ(s.bridge.received, 0u);                 // nobody sent cmd_vel on this domain
  EXPECT_EQ(s.guard.accepted, 0u);
}

TEST(ServeLoop, AnUpdateBeforeActivationDoesNothing) {
  ServeLoop loop;
  loop.configure(config::loadRobotSetup(shippedFiles()), {88, true});
  const TickReport r = loop.update();
  EXPECT_FALSE(r.controlled);
  EXPECT_FALSE(r.estopped);
  EXPECT_FALSE(loop.stopped());
}

TEST(RobotSetup, AGaitOrFrequencyTheFilesRefuseNamesWhoChoseIt) {
  config::RobotFiles files = shippedFiles();
  files.gait = "gallop";
  try {
    (void)config::loadRobotSetup(files);
    FAIL() << "an unknown gait was accepted";
  } catch (const config::ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("controller.yaml"), std::string::npos) << what;  // no scenario: the controller file chose
    EXPECT_NE(what.find("'gallop' is not in"), std::string::npos) << what;
  }
  files = shippedFiles();
  files.step_frequency = 9.0;
  files.source = "my_robot.yaml";
  try {
    (void)config::loadRobotSetup(files);
    FAIL() << "a step frequency outside the controller's range was accepted";
  } catch (const config::ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("my_robot.yaml"), std::string::npos) << what;
    EXPECT_NE(what.find("step_frequency"), std::string::npos) << what;
  }
}

TEST(RobotSetup, TheControllerFilesFrequencyUnlessOneIsChosen) {
  const config::RobotSetup by_file = config::loadRobotSetup(shippedFiles());
  config::RobotFiles files = shippedFiles();
  files.step_frequency = 0.75;
  const config::RobotSetup chosen = config::loadRobotSetup(files);
  EXPECT_DOUBLE_EQ(chosen.params.locomotion.step_frequency, 0.75);
  EXPECT_GT(by_file.params.locomotion.step_frequency, 0.0);
  EXPECT_EQ(by_file.gait, "tripod");
}

}  // namespace
}  // namespace leggo::runtime
