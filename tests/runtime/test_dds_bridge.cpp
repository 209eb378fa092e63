// The DDS bridge on loopback only: an operator and a robot participant in
// one process find each other, a twist goes one way and odometry the other,
// and malformed samples are rejected and counted, not crashed on.
#include <gtest/gtest.h>

#include <chrono>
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

  // Hostile: too short, wrong encapsulation.
  const auto before = robot.counters();
  op.publishRawCommand(ros::Bytes{0x00, 0x01, 0x00, 0x00, 1, 2, 3});
  ros::Bytes wrong(52, 0);
  wrong[1] = 0x00;
  op.publishRawCommand(wrong);
  ASSERT_TRUE(waitFor([&] { return robot.counters().rejected >= before.rejected + 2; }, 5.0));
  ros::Twist none;
  EXPECT_FALSE(robot.takeCommand(none));  // nothing valid arrived since
}

}  // namespace
}  // namespace leggo::runtime
