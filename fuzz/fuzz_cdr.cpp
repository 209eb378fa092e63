// libFuzzer target for the CDR decoders of the DDS interface (cmd_vel's
// Twist, odom's Odometry, tf's TFMessage, robot_description's String,
// diagnostics' DiagnosticArray): any
// bytes either decode or are refused, and what decodes re-encodes to bytes
// that decode to the same message.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "leggo/ros/ros_messages.hpp"

namespace {

using namespace leggo;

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

void checkTransforms(const ros::Bytes& in) {
  ros::TFMessage m;
  if (!ros::decode(in, m)) return;
  ros::Bytes again;
  ros::encode(m, again);
  ros::TFMessage back;
  if (!ros::decode(again, back) || back.transforms.size() != m.transforms.size()) std::abort();
  for (std::size_t i = 0; i < m.transforms.size(); ++i) {
    const auto& a = m.transforms[i];
    const auto& b = back.transforms[i];
    if (a.child_frame_id != b.child_frame_id || a.header.frame_id != b.header.frame_id ||
        !same(a.translation, b.translation) || !same(a.rotation, b.rotation)) {
      std::abort();
    }
  }
}

void checkString(const ros::Bytes& in) {
  ros::String m;
  if (!ros::decode(in, m)) return;
  ros::Bytes again;
  ros::encode(m, again);
  ros::String back;
  if (!ros::decode(again, back) || back.data != m.data) std::abort();
}

void checkDiagnostics(const ros::Bytes& in) {
  ros::DiagnosticArray m;
  if (!ros::decode(in, m)) return;
  ros::Bytes again;
  ros::encode(m, again);
  ros::DiagnosticArray back;
  if (!ros::decode(again, back) || back.status.size() != m.status.size()) std::abort();
  for (std::size_t i = 0; i < m.status.size(); ++i) {
    const auto& a = m.status[i];
    const auto& b = back.status[i];
    if (a.level != b.level || a.name != b.name || a.message != b.message || a.hardware_id != b.hardware_id ||
        a.values.size() != b.values.size()) {
      std::abort();
    }
    for (std::size_t k = 0; k < a.values.size(); ++k)
      if (a.values[k].key != b.values[k].key || a.values[k].value != b.values[k].value) std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const ros::Bytes bytes(data, data + size);
  checkTwist(bytes);
  checkOdometry(bytes);
  checkTransforms(bytes);
  checkString(bytes);
  checkDiagnostics(bytes);
  return 0;
}
