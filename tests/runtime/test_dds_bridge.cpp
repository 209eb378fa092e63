// The DDS bridge on loopback only: an operator and a robot participant in
// one process find each other, a twist goes one way and odometry the other,
// and malformed samples are rejected and counted, not crashed on.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <string>
#include <thread>

#include "leggo/runtime/dds_bridge.hpp"

namespace leggo::runtime {
namespace {

template <typename F>
bool waitFor(F done, double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return done();
}

// Both participants matched, and the operator's `valid` twist taken once by
// the robot, then sent again and arrived but not yet taken: the state in
// which a flood of bad samples must not overwrite it.
void holdAValidCommand(DdsBridge& robot, DdsBridge& op, const ros::Twist& valid) {
  ASSERT_TRUE(waitFor([&] { return robot.matched() >= 2 && op.matched() >= 2; }, 10.0));
  ros::Twist got;
  ASSERT_TRUE(waitFor([&] {
    op.publish(valid);
    return robot.takeCommand(got);
  }, 5.0));
  const std::uint64_t accepted = robot.counters().accepted;
  op.publish(valid);
  ASSERT_TRUE(waitFor([&] { return robot.counters().accepted > accepted; }, 5.0));
}

TEST(DdsBridge, TwistOutOdometryBackAndHostileSamplesCounted) {
  DdsOptions options;
  options.domain = 77;  // away from anyone's default domain
  DdsBridge robot(BridgeRole::Robot, options);
  DdsBridge op(BridgeRole::Operator, options);
  ASSERT_TRUE(waitFor([&] { return robot.matched() >= 2 && op.matched() >= 2; }, 10.0));

  ros::Twist cmd;
  cmd.linear.x = 0.3;
  cmd.angular.z = -0.1;
  ros::Twist got;
  ASSERT_TRUE(waitFor([&] {
    op.publish(cmd);
    return robot.takeCommand(got);
  }, 5.0));
  EXPECT_EQ(got.linear.x, 0.3);
  EXPECT_EQ(got.angular.z, -0.1);

  ros::Odometry odom;
  odom.header.frame_id = "odom";
  odom.child_frame_id = "base_link";
  odom.position.x = 1.25;
  ros::Odometry back;
  ASSERT_TRUE(waitFor([&] {
    robot.publish(odom);
    return op.latestOdometry(back);
  }, 5.0));
  EXPECT_EQ(back.position.x, 1.25);

  ros::DiagnosticArray health;
  health.header.stamp = {6, 340000000};
  ros::DiagnosticStatus leg;
  leg.level = ros::DiagnosticStatus::kError;
  leg.name = "leggo: leg RL";
  leg.hardware_id = "RL";
  leg.message = "failed";
  leg.values = {{"joint", "tibia"}};
  health.status = {leg};
  ros::DiagnosticArray heard;
  ASSERT_TRUE(waitFor([&] {
    robot.publish(health);
    return op.latestDiagnostics(heard);
  }, 5.0));
  ASSERT_EQ(heard.status.size(), 1u);
  EXPECT_EQ(heard.status[0].level, ros::DiagnosticStatus::kError);
  EXPECT_EQ(heard.status[0].values[0].value, "tibia");

  // Hostile: too short, wrong encapsulation.
  const auto before = robot.counters();
  op.publishRawCommand(ros::Bytes{0x00, 0x01, 0x00, 0x00, 1, 2, 3});
  ros::Bytes wrong(52, 0);
  wrong[1] = 0x00;
  op.publishRawCommand(wrong);
  ASSERT_TRUE(waitFor([&] { return robot.counters().malformed >= before.malformed + 2; }, 5.0));
  ros::Twist none;
  EXPECT_FALSE(robot.takeCommand(none));  // nothing valid arrived since
}

// A NaN flood beside a valid publisher: validation in the listener keeps the
// latest *valid* sample, so the flood can never overwrite it (the tick used
// to see mostly NaN and walk at a third of the command).
TEST(DdsBridge, AFloodOfNaNNeverOverwritesTheLastValidCommand) {
  DdsOptions options;
  options.domain = 78;
  DdsBridge robot(BridgeRole::Robot, options);
  DdsBridge op(BridgeRole::Operator, options);
  ros::Twist valid;
  valid.linear.x = 0.38;
  ros::Twist got;
  // A valid sample arrives and waits for the tick (not taken yet) ...
  ASSERT_NO_FATAL_FAILURE(holdAValidCommand(robot, op, valid));
  // ... then the flood.
  ros::Twist nan;
  nan.linear.x = std::nan("");
  for (int k = 0; k < 300; ++k) {
    op.publish(nan);
    if (k % 50 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  ASSERT_TRUE(waitFor([&] { return robot.counters().invalid >= 20; }, 5.0));
  ASSERT_TRUE(robot.takeCommand(got));
  EXPECT_EQ(got.linear.x, 0.38);
  const BridgeCounters c = robot.counters();
  EXPECT_EQ(c.received, c.accepted + c.invalid + c.absurd + c.malformed + c.other_writer);
}

// A twist beyond ten times the robot's limits (vx = 1e308 drove it at top
// speed, wz = 1e308 spun it at 2 rad/s) is rejected in the listener and
// counted, like NaN: it never replaces the last valid command.
TEST(DdsBridge, ATwistBeyondTenTimesTheLimitsIsRejectedAndCounted) {
  DdsOptions options;
  options.domain = 86;  // 84 is the README check's
  options.command_limits = {1.2, 1.0, 0.5};
  DdsBridge robot(BridgeRole::Robot, options);
  DdsBridge op(BridgeRole::Operator, options);
  ros::Twist valid;
  valid.linear.x = 0.4;
  ros::Twist got;
  ASSERT_NO_FATAL_FAILURE(holdAValidCommand(robot, op, valid));
  ros::Twist fast, spin, sideways;
  fast.linear.x = 1e308;
  spin.angular.z = 1e308;
  sideways.linear.y = -12.5;  // just beyond 10 × 1.2 m/s
  for (const ros::Twist& t : {fast, spin, sideways}) op.publish(t);
  ASSERT_TRUE(waitFor([&] { return robot.counters().absurd >= 3; }, 5.0));
  ASSERT_TRUE(robot.takeCommand(got));
  EXPECT_EQ(got.linear.x, 0.4);
  EXPECT_EQ(got.angular.z, 0.0);
  const BridgeCounters c = robot.counters();
  EXPECT_EQ(c.absurd, 3u);
  EXPECT_EQ(c.invalid, 0u);
  EXPECT_EQ(c.received, c.accepted + c.invalid + c.absurd + c.malformed + c.other_writer);
}

// Two operators at once (+0.5 and −0.5 m/s): the first owns cmd_vel, the
// second is counted and ignored until the first falls silent, then takes over.
TEST(DdsBridge, TheFirstActiveWriterOwnsCmdVelUntilItFallsSilent) {
  DdsOptions options;
  options.domain = 79;
  options.takeover_after = 0.3;
  DdsBridge robot(BridgeRole::Robot, options);
  DdsBridge first(BridgeRole::Operator, options);
  DdsBridge second(BridgeRole::Operator, options);
  ASSERT_TRUE(waitFor([&] { return robot.matched() >= 4 && first.matched() >= 2 && second.matched() >= 2; }, 10.0))
      << robot.matched() << " " << first.matched() << " " << second.matched();
  ros::Twist forward, back, got;
  forward.linear.x = 0.5;
  back.linear.x = -0.5;
  ASSERT_TRUE(waitFor([&] {
    first.publish(forward);
    return robot.takeCommand(got);
  }, 5.0));
  for (int k = 0; k < 20; ++k) {  // both at 100 Hz for 0.2 s
    first.publish(forward);
    second.publish(back);
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    if (robot.takeCommand(got)) {
      EXPECT_EQ(got.linear.x, 0.5) << "the second writer got through at " << k;
    }
  }
  ASSERT_TRUE(waitFor([&] { return robot.counters().other_writer >= 10; }, 5.0));
  EXPECT_EQ(robot.counters().writers, 2u);
  EXPECT_EQ(robot.counters().handovers, 0u);
  // The first falls silent; after takeover_after the second owns cmd_vel.
  std::this_thread::sleep_for(std::chrono::milliseconds(400));
  ASSERT_TRUE(waitFor([&] {
    second.publish(back);
    return robot.takeCommand(got) && got.linear.x == -0.5;
  }, 5.0));
  EXPECT_EQ(robot.counters().handovers, 1u);
}

// A reader that joins after the robot published its fixed frames and URDF
// (an rviz started late) gets both, and then gets them again: each join is
// answered by the latched samples once more, as Fast-DDS 2.9 now and then
// never hands a late joiner the sample its writer holds
// (eProsima/Fast-DDS#3822). Without relatchForNewReaders the operator would
// count exactly two.
TEST(DdsBridge, ALateReaderGetsTheFixedFramesAndTheUrdfAndThenThemAgain) {
  DdsOptions options;
  options.domain = 76;
  DdsBridge robot(BridgeRole::Robot, options);
  ros::TFMessage fixed;
  fixed.transforms.resize(3);
  fixed.transforms[2].child_frame_id = "imu";
  robot.publishStatic(fixed);
  robot.publishRobotDescription("<robot name=\"late\"/>");
  DdsBridge op(BridgeRole::Operator, options);
  ros::TFMessage live, dynamic, got;
  live.transforms.resize(1);
  std::string urdf;
  const auto tick = [&] {  // as the serve loop does at 50 Hz: live tf, then the check for joins
    robot.publish(live);
    robot.relatchForNewReaders();
  };
  ASSERT_TRUE(waitFor([&] {
    tick();
    return op.latestTransforms(dynamic, got) && op.robotDescription(urdf);
  }, 20.0));
  ASSERT_EQ(got.transforms.size(), 3u);
  EXPECT_EQ(got.transforms[2].child_frame_id, "imu");
  EXPECT_EQ(urdf, "<robot name=\"late\"/>");
  EXPECT_TRUE(waitFor([&] {
    tick();
    return op.counters().latched_received >= 4;
  }, 15.0)) << op.counters().latched_received << " latched samples";
}

}  // namespace
}  // namespace leggo::runtime
