// CDR of the ROS 2 messages against reference encodings written out here by
// hand from the message definitions (offsets and padding counted in the
// comments), and hostile samples rejected.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "leggo/ros/ros_messages.hpp"
#include "leggo/runtime/slam_pose_in.hpp"

namespace leggo::ros {
namespace {

// Reference bytes, built field by field with the padding spelled out.
struct Ref {
  Bytes b{0x00, 0x01, 0x00, 0x00};  // CDR little-endian encapsulation, options 0
  void f64(double v) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &v, 8);
    for (int i = 0; i < 8; ++i) b.push_back(static_cast<std::uint8_t>(bits >> (8 * i)));
  }
  void u32(std::uint32_t v) {
    for (int i = 0; i < 4; ++i) b.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  void pad(int n) {
    for (int i = 0; i < n; ++i) b.push_back(0);
  }
  void text(const char* s) {  // the characters and the terminating NUL
    for (const char* c = s; *c; ++c) b.push_back(static_cast<std::uint8_t>(*c));
    b.push_back(0);
  }
};

TEST(RosMessages, TwistIsFiftyTwoBytesOfSixDoubles) {
  Twist t;
  t.linear = {0.5, -0.25, 0.0};
  t.angular = {0.0, 0.0, 0.3};
  Ref r;
  for (double v : {0.5, -0.25, 0.0, 0.0, 0.0, 0.3}) r.f64(v);  // offsets 0, 8, ..., 40
  Bytes out;
  encode(t, out);
  EXPECT_EQ(out.size(), 52u);
  EXPECT_EQ(out, r.b);
  Twist back;
  ASSERT_TRUE(decode(out, back));
  EXPECT_EQ(back.linear.y, -0.25);
  EXPECT_EQ(back.angular.z, 0.3);
}

TEST(RosMessages, ImuWithHeaderPaddingMatchesTheReference) {
  Imu m;
  m.header.stamp = {12, 500000000};
  m.header.frame_id = "base_link";  // 9 characters + NUL: forces padding before the doubles
  m.orientation = {0.0, 0.0, 0.1, 0.995};
  m.angular_velocity = {0.01, -0.02, 0.03};
  m.linear_acceleration = {0.1, 0.2, 9.81};
  m.orientation_covariance[0] = 1e-4;
  Ref r;
  r.u32(12);           // stamp.sec        @0
  r.u32(500000000);    // stamp.nanosec    @4
  r.u32(10);           // frame_id length  @8
  r.text("base_link"); // @12..21
  r.pad(2);            // to @24: doubles align to 8
  for (double v : {0.0, 0.0, 0.1, 0.995}) r.f64(v);  // orientation x y z w
  r.f64(1e-4);
  for (int i = 0; i < 8; ++i) r.f64(0.0);             // orientation_covariance
  for (double v : {0.01, -0.02, 0.03}) r.f64(v);
  for (int i = 0; i < 9; ++i) r.f64(0.0);
  for (double v : {0.1, 0.2, 9.81}) r.f64(v);
  for (int i = 0; i < 9; ++i) r.f64(0.0);
  Bytes out;
  encode(m, out);
  EXPECT_EQ(out, r.b);
}

TEST(RosMessages, JointStateSequencesMatchTheReference) {
  JointState m;
  m.header.stamp = {1, 2};
  m.header.frame_id = "";
  m.name = {"FL_coxa", "FL_femur"};
  m.position = {0.1, -0.2};
  m.velocity = {1.5, 0.0};
  m.effort = {3.0, -4.0};
  Ref r;
  r.u32(1);
  r.u32(2);
  r.u32(1);          // empty frame_id: length 1 (the NUL) @8
  r.text("");        // @12
  r.pad(3);          // to @16
  r.u32(2);          // name: 2 strings @16
  r.u32(8);          // "FL_coxa" + NUL @20
  r.text("FL_coxa"); // @24..31
  r.u32(9);          // @32
  r.text("FL_femur");// @36..44
  r.pad(3);          // to @48
  r.u32(2);          // position: 2 doubles @48
  r.pad(4);          // to @56
  r.f64(0.1), r.f64(-0.2);
  r.u32(2);          // velocity @72
  r.pad(4);
  r.f64(1.5), r.f64(0.0);
  r.u32(2);          // effort @96
  r.pad(4);
  r.f64(3.0), r.f64(-4.0);
  Bytes out;
  encode(m, out);
  EXPECT_EQ(out, r.b);
}

TEST(RosMessages, OdometryRoundTripsAndMatchesTheReferenceLayout) {
  Odometry m;
  m.header.stamp = Time::fromSeconds(3.25);
  m.header.frame_id = "odom";
  m.child_frame_id = "base_link";
  m.position = {1.0, 2.0, 0.39};
  m.orientation = {0.0, 0.0, 0.0, 1.0};
  m.twist.linear = {0.5, 0.0, 0.0};
  m.pose_covariance[35] = 0.1;
  Ref r;
  r.u32(3);
  r.u32(250000000);
  r.u32(5);
  r.text("odom");       // @12..16
  r.pad(3);             // to @20 for the next length
  r.u32(10);            // child_frame_id length @20
  r.text("base_link");  // @24..33
  r.pad(6);             // to @40
  for (double v : {1.0, 2.0, 0.39, 0.0, 0.0, 0.0, 1.0}) r.f64(v);
  for (int i = 0; i < 35; ++i) r.f64(0.0);
  r.f64(0.1);
  for (double v : {0.5, 0.0, 0.0, 0.0, 0.0, 0.0}) r.f64(v);
  for (int i = 0; i < 36; ++i) r.f64(0.0);
  Bytes out;
  encode(m, out);
  EXPECT_EQ(out, r.b);
  Odometry back;
  ASSERT_TRUE(decode(out, back));
  EXPECT_EQ(back.child_frame_id, "base_link");
  EXPECT_EQ(back.position.z, 0.39);
  EXPECT_EQ(back.pose_covariance[35], 0.1);
}

TEST(RosMessages, PoseWithCovarianceStampedMatchesTheReferenceLayoutAndBecomesACorrection) {
  PoseWithCovarianceStamped m;
  m.header.stamp = Time::fromSeconds(12.5);
  m.header.frame_id = "map";
  m.position = {4.0, -1.5, 0.4};
  const double yaw = 0.3;
  m.orientation = {0.0, 0.0, std::sin(yaw / 2), std::cos(yaw / 2)};
  m.covariance[0] = 0.01;   // x x
  m.covariance[1] = 0.002;  // x y
  m.covariance[5] = 0.003;  // x yaw
  m.covariance[7] = 0.02;   // y y
  m.covariance[14] = 9.0;   // z z: not the correction's
  m.covariance[30] = 0.003;  // yaw x
  m.covariance[35] = 0.001;  // yaw yaw
  m.covariance[6] = 0.002;   // y x
  Ref r;
  r.u32(12);
  r.u32(500000000);
  r.u32(4);
  r.text("map");  // @12..16: the doubles start aligned at @16
  for (double v : {4.0, -1.5, 0.4, 0.0, 0.0, std::sin(yaw / 2), std::cos(yaw / 2)}) r.f64(v);
  for (double v : m.covariance) r.f64(v);
  Bytes out;
  encode(m, out);
  EXPECT_EQ(out, r.b);
  PoseWithCovarianceStamped back;
  ASSERT_TRUE(decode(out, back));
  EXPECT_EQ(back.header.frame_id, "map");
  EXPECT_EQ(back.covariance[35], 0.001);
  out.pop_back();
  EXPECT_FALSE(decode(out, back));
  // As the controller takes it: stamp, x, y, heading, the (x, y, yaw) block.
  const control::PoseCorrection c = runtime::poseCorrectionFrom(m);
  EXPECT_EQ(c.stamp, 12.5);
  EXPECT_EQ(c.x, 4.0);
  EXPECT_EQ(c.y, -1.5);
  EXPECT_NEAR(c.yaw, yaw, 1e-12);
  EXPECT_EQ(c.covariance(0, 0), 0.01);
  EXPECT_EQ(c.covariance(0, 1), 0.002);
  EXPECT_EQ(c.covariance(0, 2), 0.003);
  EXPECT_EQ(c.covariance(1, 1), 0.02);
  EXPECT_EQ(c.covariance(2, 0), 0.003);
  EXPECT_EQ(c.covariance(2, 2), 0.001);
  // Not a unit quaternion: a heading that is not a number (refused downstream).
  m.orientation = {0.0, 0.0, 0.5, 0.5};
  EXPECT_TRUE(std::isnan(runtime::poseCorrectionFrom(m).yaw));
}

TEST(RosMessages, PathAndPoseStampedMatchTheReferenceLayout) {
  Path m;
  m.header.stamp = {2, 0};
  m.header.frame_id = "map";
  PoseStamped a, b;
  a.header.frame_id = "map";
  a.position = {1.0, 0.0, 0.0};
  b.header = {{2, 5}, "m"};
  b.position = {2.0, 1.0, 0.0};
  b.orientation = {0.0, 0.0, 1.0, 0.0};
  m.poses = {a, b};
  Ref r;
  r.u32(2);
  r.u32(0);
  r.u32(4);
  r.text("map");  // @12..16
  r.u32(2);       // the sequence's length @16
  r.u32(0);       // a's stamp @20
  r.u32(0);
  r.u32(4);
  r.text("map");  // @32..36
  r.pad(4);       // to @40 for the doubles
  for (double v : {1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0}) r.f64(v);  // @40..96
  r.u32(2);       // b's stamp @96
  r.u32(5);
  r.u32(2);
  r.text("m");    // @108..110
  r.pad(2);       // to @112
  for (double v : {2.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0}) r.f64(v);
  Bytes out;
  encode(m, out);
  EXPECT_EQ(out, r.b);
  Path back;
  ASSERT_TRUE(decode(out, back));
  ASSERT_EQ(back.poses.size(), 2u);
  EXPECT_EQ(back.poses[1].position.y, 1.0);
  EXPECT_EQ(back.poses[1].header.frame_id, "m");
  // A length the sample cannot hold is refused before anything is allocated.
  Bytes lying = out;
  lying[20] = 0xff;
  lying[21] = 0xff;
  lying[22] = 0xff;
  EXPECT_FALSE(decode(lying, back));
  EXPECT_EQ(back.poses.size(), 2u);
  PoseStamped goal;
  encode(b, out);
  ASSERT_TRUE(decode(out, goal));
  EXPECT_EQ(goal.orientation.z, 1.0);
  out.push_back(0);
  EXPECT_FALSE(decode(out, goal));
}

TEST(RosMessages, TfMessageMatchesTheReferenceAndRoundTrips) {
  TFMessage m;
  TransformStamped t;
  t.header.stamp = {7, 500};
  t.header.frame_id = "odom";
  t.child_frame_id = "base_link";
  t.translation = {1.0, -2.0, 0.39};
  t.rotation = {0.0, 0.0, 0.6, 0.8};
  m.transforms = {t};
  Ref r;
  r.u32(1);             // one transform @0
  r.u32(7);             // stamp.sec @4
  r.u32(500);           // stamp.nanosec @8
  r.u32(5);             // "odom" + NUL @12
  r.text("odom");       // @16..20
  r.pad(3);             // to @24
  r.u32(10);            // "base_link" + NUL @24
  r.text("base_link");  // @28..37
  r.pad(2);             // to @40: doubles align to 8
  for (double v : {1.0, -2.0, 0.39, 0.0, 0.0, 0.6, 0.8}) r.f64(v);  // translation, rotation x y z w
  Bytes out;
  encode(m, out);
  EXPECT_EQ(out, r.b);
  TFMessage back;
  ASSERT_TRUE(decode(out, back));
  ASSERT_EQ(back.transforms.size(), 1u);
  EXPECT_EQ(back.transforms[0].child_frame_id, "base_link");
  EXPECT_EQ(back.transforms[0].rotation.w, 0.8);
  // A count far beyond what the bytes hold is refused, not allocated.
  Bytes hostile = out;
  hostile[4] = 0xff, hostile[5] = 0xff, hostile[6] = 0xff, hostile[7] = 0x7f;
  EXPECT_FALSE(decode(hostile, back));
}

TEST(RosMessages, StringAndClockMatchTheReference) {
  Ref r;
  r.u32(6);
  r.text("<urdf");  // length counts the NUL
  Bytes out;
  encode(String{"<urdf"}, out);
  EXPECT_EQ(out, r.b);
  String back;
  ASSERT_TRUE(decode(out, back));
  EXPECT_EQ(back.data, "<urdf");
  out.push_back(0), out.push_back(0);  // a writer's padding to 4 bytes is accepted
  EXPECT_TRUE(decode(out, back));
  out.push_back(0), out.push_back(0);  // more is not
  EXPECT_FALSE(decode(out, back));
  Ref c;
  c.u32(12);
  c.u32(250000000);
  encode(Clock{Time::fromSeconds(12.25)}, out);
  EXPECT_EQ(out, c.b);
}

TEST(RosMessages, DiagnosticArrayMatchesTheReferenceAndRoundTrips) {
  DiagnosticArray m;
  m.header.stamp = {3, 9};
  DiagnosticStatus s;
  s.level = DiagnosticStatus::kError;
  s.name = "leg";
  s.message = "down";
  s.hardware_id = "RL";
  s.values = {{"j", "tibia"}};
  m.status = {s};
  Ref r;
  r.u32(3);            // stamp.sec @0
  r.u32(9);            // stamp.nanosec @4
  r.u32(1);            // frame_id "" is one NUL @8
  r.text("");          // @12
  r.pad(3);            // to @16
  r.u32(1);            // one status @16
  r.b.push_back(2);    // level, a byte @20: no alignment
  r.pad(3);            // to @24
  r.u32(4);            // "leg" @24
  r.text("leg");       // @28..31
  r.u32(5);            // "down" @32
  r.text("down");      // @36..40
  r.pad(3);            // to @44
  r.u32(3);            // "RL" @44
  r.text("RL");        // @48..50
  r.pad(1);            // to @52
  r.u32(1);            // one key-value @52
  r.u32(2);            // "j" @56
  r.text("j");         // @60..61
  r.pad(2);            // to @64
  r.u32(6);            // "tibia" @64
  r.text("tibia");     // @68..73
  Bytes out;
  encode(m, out);
  EXPECT_EQ(out, r.b);
  DiagnosticArray back;
  ASSERT_TRUE(decode(out, back));
  ASSERT_EQ(back.status.size(), 1u);
  EXPECT_EQ(back.status[0].level, DiagnosticStatus::kError);
  EXPECT_EQ(back.status[0].hardware_id, "RL");
  ASSERT_EQ(back.status[0].values.size(), 1u);
  EXPECT_EQ(back.status[0].values[0].value, "tibia");
  // A status count far beyond what the bytes hold is refused, not allocated.
  Bytes hostile = out;
  hostile[20] = 0xff, hostile[21] = 0xff, hostile[22] = 0xff, hostile[23] = 0x7f;
  EXPECT_FALSE(decode(hostile, back));
  Bytes cut(out.begin(), out.end() - 6);
  EXPECT_FALSE(decode(cut, back));
}

TEST(RosMessages, MalformedSamplesAreRejected) {
  Bytes good;
  encode(Twist{{0.1, 0, 0}, {0, 0, 0}}, good);
  Twist t;
  Bytes short_sample(good.begin(), good.end() - 1);
  EXPECT_FALSE(decode(short_sample, t));
  Bytes long_sample = good;
  long_sample.push_back(0);
  EXPECT_FALSE(decode(long_sample, t));
  Bytes big_endian = good;
  big_endian[1] = 0x00;  // CDR_BE: not what ROS 2 sends on these machines
  EXPECT_FALSE(decode(big_endian, t));
  EXPECT_FALSE(decode(Bytes{}, t));
  // An odometry whose string length runs past the end.
  Odometry o;
  Bytes odom;
  encode(o, odom);
  odom[12] = 0xff;
  odom[13] = 0xff;
  Odometry back;
  EXPECT_FALSE(decode(odom, back));
}

}  // namespace
}  // namespace leggo::ros
