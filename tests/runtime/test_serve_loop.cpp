// The serve loop as a library (runtime/serve_loop.hpp): configured from the
// robot's files alone, its lifecycle on a scripted plant — ticks that answer,
// a silence that e-stops the robot once, the plant's return — and what
// deactivate() keeps. The plant here is a stub that holds the robot seated;
// the loop on a real driver is cli.hardware_boundary's.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <thread>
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

// Sends, then ticks `loop` once per `pause` of wall time until `done`,
// sending again every `resend` ticks while discovery has not matched the
// participants yet; at most `ticks` ticks. Whether it got done.
bool tickUntil(ServeLoop& loop, const std::function<void()>& send, const std::function<bool()>& done,
               std::chrono::milliseconds pause, int resend, int ticks = 1000) {
  send();
  for (int k = 0; k < ticks && !done(); ++k) {
    loop.update();
    std::this_thread::sleep_for(pause);
    if (k % resend == resend - 1) send();
  }
  return done();
}

// A PoseWithCovarianceStamped written out by hand (CDR, little-endian; the
// header's frame "map", then 7 + 36 doubles from offset 16): the pose as an
// independent SLAM would put it on the wire, not through ros::encode.
ros::Bytes slamPoseBytes(double stamp, double x, double y, double yaw, double variance) {
  ros::Bytes b{0x00, 0x01, 0x00, 0x00};
  const auto u32 = [&](std::uint32_t v) {
    for (int i = 0; i < 4; ++i) b.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  };
  const auto f64 = [&](double v) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &v, 8);
    for (int i = 0; i < 8; ++i) b.push_back(static_cast<std::uint8_t>(bits >> (8 * i)));
  };
  const double whole = std::floor(stamp);
  u32(static_cast<std::uint32_t>(whole));
  u32(static_cast<std::uint32_t>(std::llround((stamp - whole) * 1e9)));
  u32(4);
  for (char c : std::string("map")) b.push_back(static_cast<std::uint8_t>(c));
  b.push_back(0);
  for (double v : {x, y, 0.0, 0.0, 0.0, std::sin(yaw / 2), std::cos(yaw / 2)}) f64(v);
  for (int i = 0; i < 36; ++i) f64(i % 7 == 0 ? variance : 0.0);  // the diagonal
  return b;
}

TEST(ServeLoop, TakesASlamsPosesOverDdsFusingTheGoodAndCountingTheRest) {
  config::RobotFiles files = shippedFiles();
  files.controller_overrides = {{"localization.enabled", "true", "test", 0, ""},
                                {"localization.max_latency", "2.0", "test", 0, ""}};  // s: DDS on a loaded machine
  const config::RobotSetup setup = config::loadRobotSetup(files);
  ScriptedPlant plant(setup.robot, setup.runtime.machine.sit_height, 1 << 30, 0);
  ServeLoop loop;
  loop.configure(setup, {89, true});
  loop.activate(plant);
  DdsOptions options;
  options.domain = 89;
  DdsBridge slam(BridgeRole::Operator, options);
  const auto& counts = loop.robot().controller().localizer().counts;
  const auto count = [&](control::CorrectionResult r) { return counts[static_cast<std::size_t>(r)]; };
  const auto total = [&] {
    long n = 0;
    for (long c : counts) n += c;
    return n;
  };
  // Each pose published once, stamped on the plant's clock, the loop ticking
  // at a tick per 10 ms of wall time until the controller has judged it.
  const auto send = [&](const ros::Bytes& bytes) {
    const long before = total();
    return tickUntil(loop, [&] { slam.publishRawPose(bytes); }, [&] { return total() > before; },
                     std::chrono::milliseconds(10), 50);
  };
  for (int k = 0; k < 80; ++k) loop.update();  // some odometry first
  const double nan = std::numeric_limits<double>::quiet_NaN();
  ASSERT_TRUE(send(slamPoseBytes(loop.plantTime(), 1.0, 2.0, 0.5, 1e-4)));
  EXPECT_EQ(count(control::CorrectionResult::Fused), 1);
  EXPECT_TRUE(loop.robot().controller().localizer().localized);
  EXPECT_NEAR(loop.robot().controller().mapEstimate().position.x(), 1.0, 0.01);
  ASSERT_TRUE(send(slamPoseBytes(loop.plantTime(), nan, 2.0, 0.5, 1e-4)));
  EXPECT_EQ(count(control::CorrectionResult::NotFinite), 1);
  ASSERT_TRUE(send(slamPoseBytes(loop.plantTime() + 60.0, 1.0, 2.0, 0.5, 1e-4)));
  EXPECT_EQ(count(control::CorrectionResult::FromTheFuture), 1);
  ASSERT_TRUE(send(slamPoseBytes(loop.plantTime(), 11.0, 2.0, 0.5, 1e-4)));  // 10 m away
  EXPECT_EQ(count(control::CorrectionResult::Jump), 1);
  ASSERT_TRUE(send(slamPoseBytes(loop.plantTime(), 1.0, 2.0, 0.5, -1e-4)));
  EXPECT_EQ(count(control::CorrectionResult::NotPositiveDefinite), 1);
  // Bytes that do not decode never reach the controller; the bridge counts them.
  slam.publishRawPose({0x00, 0x01, 0x00, 0x00, 0x01});
  for (int k = 0; k < 50; ++k) {
    loop.update();
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  // The map → odom transform on rt/tf beside odom → base_link.
  // Up to 15 s of wall time: under the sanitizers, beside another test, a
  // late joiner's latched tf_static can wait for the writer's heartbeats,
  // or for the re-sends after its join (DdsBridge::relatchForNewReaders).
  ros::TFMessage dynamic, fixed;
  bool heard = false;
  const bool both = tickUntil(
      loop, [] {},
      [&] {
        heard = slam.latestTransforms(dynamic, fixed);
        return heard && dynamic.transforms.size() == 2;
      },
      std::chrono::milliseconds(10), 500, 1500);
  ASSERT_TRUE(both) << (heard ? "rt/tf carried " + std::to_string(dynamic.transforms.size()) + " transforms, not 2"
                              : std::string("rt/tf or the latched rt/tf_static never reached the operator"));
  EXPECT_EQ(dynamic.transforms[1].header.frame_id, "map");
  EXPECT_EQ(dynamic.transforms[1].child_frame_id, "odom");
  const ServeSummary summary = loop.deactivate();
  EXPECT_GE(summary.bridge.slam_received, 6u);
  EXPECT_GE(summary.bridge.slam_malformed, 1u);
  EXPECT_EQ(count(control::CorrectionResult::Fused), 1);  // the robot walks on its own estimate
}

TEST(ServeLoop, WalksAPlanOrAGoalFromDdsAndRefusesBadOnes) {
  const config::RobotSetup setup = config::loadRobotSetup(shippedFiles());
  ScriptedPlant plant(setup.robot, setup.runtime.machine.sit_height, 1 << 30, 0);
  ServeLoop loop;
  loop.configure(setup, {90, true});
  loop.activate(plant);
  DdsOptions options;
  options.domain = 90;
  DdsBridge planner(BridgeRole::Operator, options);
  const control::PathFollowerData& path = loop.robot().controller().path();
  const auto until = [&](const std::function<void()>& send, const std::function<bool()>& done) {
    return tickUntil(loop, send, done, std::chrono::milliseconds(5), 100);
  };
  ros::Path plan;
  plan.header.frame_id = "map";
  for (int i = 0; i < 50; ++i) {
    ros::PoseStamped p;
    p.position = {0.2 * i, 0.1 * std::sin(0.2 * i), 0.0};
    plan.poses.push_back(p);
  }
  ASSERT_TRUE(until([&] { planner.publish(plan); }, [&] { return path.active; }));
  EXPECT_EQ(path.points.size(), 50u);
  EXPECT_TRUE(path.points.back().has_heading);  // the last pose's, the identity: 0
  EXPECT_EQ(path.points.back().heading, 0.0);
  EXPECT_EQ(path.speed, setup.runtime.path_speed);
  // An operator who asks to move takes over.
  ros::Twist move;
  move.linear.x = 0.2;
  ASSERT_TRUE(until([&] { planner.publish(move); }, [&] { return !path.active; }));
  // Refused: a NaN, one point, a frame other than map; the summary counts them.
  ros::Path bad = plan;
  bad.poses[7].position.y = std::numeric_limits<double>::quiet_NaN();
  ros::Path one = plan;
  one.poses.resize(1);
  ros::Path odom = plan;
  odom.header.frame_id = "odom";
  const auto judged = [&] { return loop.paths().refused + loop.paths().wrong_frame; };
  for (const ros::Path* p : {&bad, &one, &odom}) {
    const auto before = judged();
    ASSERT_TRUE(until([&] { planner.publish(*p); }, [&] { return judged() > before; })) << p->header.frame_id;
    EXPECT_FALSE(path.active);
  }
  EXPECT_EQ(loop.paths().refused, 2u);  // the NaN and the single point
  EXPECT_EQ(loop.paths().wrong_frame, 1u);
  // A goal: walked from where the robot is in the map.
  ros::PoseStamped goal;
  goal.header.frame_id = "map";
  goal.position = {3.0, 1.0, 0.0};
  goal.orientation = {0.0, 0.0, std::sin(0.25), std::cos(0.25)};
  ASSERT_TRUE(until([&] { planner.publish(goal); }, [&] { return path.active; }));
  ASSERT_EQ(path.points.size(), 2u);
  EXPECT_EQ(path.points[1].x, 3.0);
  EXPECT_NEAR(path.points[1].heading, 0.5, 1e-12);
  EXPECT_NEAR(path.points[0].x, loop.robot().controller().mapEstimate().position.x(), 0.05);
  const ServeSummary s = loop.deactivate();
  EXPECT_GE(s.paths.accepted, 2u);
  EXPECT_EQ(s.paths.cancelled, 1u);
  EXPECT_GE(s.bridge.path_received, 5u);
}

TEST(ServeLoop, AnUpdateBeforeActivationDoesNothing) {
  ServeLoop loop;
  loop.configure(config::loadRobotSetup(shippedFiles()), {91, true});  // its own domain: ctest runs tests side by side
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
