// libFuzzer target for the CDR decoders of the DDS interface (cmd_vel's
// Twist, odom's Odometry): any bytes either decode or are refused, and what
// decodes re-encodes to bytes that decode to the same message.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "leggo/runtime/ros_messages.hpp"

namespace {

using namespace leggo::runtime;

// Bitwise equality, so that NaN payloads compare equal to themselves.
template <typename T>
bool same(const T& a, const T& b) {
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}

void checkTwist(const ros::Bytes& in) {
  ros::Twist m;
  if (!ros::decode(in, m)) return;
  ros::Bytes again;
  ros::encode(m, again);
  ros::Twist back;
  if (!ros::decode(again, back) || !same(back.linear, m.linear) || !same(back.angular, m.angular)) std::abort();
}

void checkOdometry(const ros::Bytes& in) {
  ros::Odometry m;
  if (!ros::decode(in, m)) return;
  ros::Bytes again;
  ros::encode(m, again);
  ros::Odometry back;
  if (!ros::decode(again, back) || back.header.frame_id != m.header.frame_id ||
      back.child_frame_id != m.child_frame_id || !same(back.position, m.position)) {
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const ros::Bytes bytes(data, data + size);
  checkTwist(bytes);
  checkOdometry(bytes);
  return 0;
}
