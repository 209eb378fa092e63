#include "leggo/ros/ros_messages.hpp"

#include <cmath>
#include <cstring>
#include <utility>

namespace leggo::ros {
namespace {

constexpr std::size_t kHeader = 4;  // encapsulation: CDR, little-endian

// XCDR1 writer: alignment counts from the end of the encapsulation header.
class Writer {
 public:
  explicit Writer(Bytes& out) : out_(out) {
    out_.clear();
    out_.push_back(0x00);  // encapsulation: CDR_LE
    out_.push_back(0x01);
    out_.push_back(0x00);  // options
    out_.push_back(0x00);
  }
  void align(std::size_t n) {
    while ((out_.size() - kHeader) % n != 0) out_.push_back(0);
  }
  template <typename T>
  void put(T v) {
    align(sizeof(T));
    std::uint8_t b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));  // the machines we run on are little-endian
    for (std::uint8_t byte : b) out_.push_back(byte);
  }
  void str(const std::string& s) {
    put<std::uint32_t>(static_cast<std::uint32_t>(s.size() + 1));
    for (char c : s) out_.push_back(static_cast<std::uint8_t>(c));
    out_.push_back(0);
  }
  void vec3(const Vector3& v) { put(v.x), put(v.y), put(v.z); }
  void quat(const Quaternion& q) { put(q.x), put(q.y), put(q.z), put(q.w); }
  void header(const Header& h) {
    put<std::int32_t>(h.stamp.sec);
    put<std::uint32_t>(h.stamp.nanosec);
    str(h.frame_id);
  }
  template <std::size_t N>
  void doubles(const std::array<double, N>& a) {
    for (double d : a) put(d);
  }
  void strings(const std::vector<std::string>& v) {
    put<std::uint32_t>(static_cast<std::uint32_t>(v.size()));
    for (const auto& s : v) str(s);
  }
  void sequence(const std::vector<double>& v) {
    put<std::uint32_t>(static_cast<std::uint32_t>(v.size()));
    for (double d : v) put(d);
  }

 private:
  Bytes& out_;
};

class Reader {
 public:
  explicit Reader(const Bytes& in) : in_(in) {}
  bool encapsulationOk() const { return in_.size() >= kHeader && in_[0] == 0x00 && in_[1] == 0x01; }
  template <typename T>
  bool get(T& v) {
    while ((pos_ - kHeader) % sizeof(T) != 0) ++pos_;
    if (pos_ + sizeof(T) > in_.size()) return false;
    std::memcpy(&v, in_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return true;
  }
  bool str(std::string& s) {
    std::uint32_t n = 0;
    if (!get(n) || n == 0 || pos_ + n > in_.size()) return false;  // a hostile length stops here
    s.assign(reinterpret_cast<const char*>(in_.data() + pos_), n - 1);
    pos_ += n;
    return true;
  }
  bool vec3(Vector3& v) { return get(v.x) && get(v.y) && get(v.z); }
  bool quat(Quaternion& q) { return get(q.x) && get(q.y) && get(q.z) && get(q.w); }
  bool header(Header& h) { return get(h.stamp.sec) && get(h.stamp.nanosec) && str(h.frame_id); }
  template <std::size_t N>
  bool doubles(std::array<double, N>& a) {
    for (double& d : a)
      if (!get(d)) return false;
    return true;
  }
  bool atEnd() const { return pos_ == in_.size(); }
  /// At the end, or only the up-to-3 bytes of padding a writer may add to
  /// round the payload to 4 bytes (after a string's final NUL).
  bool atEndOrPadding() const { return pos_ <= in_.size() && in_.size() - pos_ < 4; }

 private:
  const Bytes& in_;
  std::size_t pos_ = kHeader;
};

}  // namespace

Time Time::fromSeconds(double t) {
  Time out;
  const double s = std::floor(t);
  out.sec = static_cast<std::int32_t>(s);
  out.nanosec = static_cast<std::uint32_t>(std::llround((t - s) * 1e9) % 1000000000LL);
  return out;
}

void encode(const Twist& m, Bytes& out) {
  Writer w(out);
  w.vec3(m.linear);
  w.vec3(m.angular);
}

void encode(const Imu& m, Bytes& out) {
  Writer w(out);
  w.header(m.header);
  w.quat(m.orientation);
  w.doubles(m.orientation_covariance);
  w.vec3(m.angular_velocity);
  w.doubles(m.angular_velocity_covariance);
  w.vec3(m.linear_acceleration);
  w.doubles(m.linear_acceleration_covariance);
}

void encode(const JointState& m, Bytes& out) {
  Writer w(out);
  w.header(m.header);
  w.strings(m.name);
  w.sequence(m.position);
  w.sequence(m.velocity);
  w.sequence(m.effort);
}

void encode(const FootContacts& m, Bytes& out) {
  Writer w(out);
  w.header(m.header);
  w.strings(m.name);
  auto bytes = [&w](const std::vector<std::uint8_t>& v) {
    w.put<std::uint32_t>(static_cast<std::uint32_t>(v.size()));
    for (const std::uint8_t b : v) w.put<std::uint8_t>(b);
  };
  bytes(m.contact);
  w.sequence(m.normal_force);
  bytes(m.contact_truth);
  w.sequence(m.normal_force_truth);
}

void encode(const Odometry& m, Bytes& out) {
  Writer w(out);
  w.header(m.header);
  w.str(m.child_frame_id);
  w.vec3(m.position);
  w.quat(m.orientation);
  w.doubles(m.pose_covariance);
  w.vec3(m.twist.linear);
  w.vec3(m.twist.angular);
  w.doubles(m.twist_covariance);
}

void encode(const PoseWithCovarianceStamped& m, Bytes& out) {
  Writer w(out);
  w.header(m.header);
  w.vec3(m.position);
  w.quat(m.orientation);
  w.doubles(m.covariance);
}

void encode(const PoseStamped& m, Bytes& out) {
  Writer w(out);
  w.header(m.header);
  w.vec3(m.position);
  w.quat(m.orientation);
}

void encode(const Path& m, Bytes& out) {
  Writer w(out);
  w.header(m.header);
  w.put<std::uint32_t>(static_cast<std::uint32_t>(m.poses.size()));
  for (const PoseStamped& p : m.poses) {
    w.header(p.header);
    w.vec3(p.position);
    w.quat(p.orientation);
  }
}

void encode(const TFMessage& m, Bytes& out) {
  Writer w(out);
  w.put<std::uint32_t>(static_cast<std::uint32_t>(m.transforms.size()));
  for (const TransformStamped& t : m.transforms) {
    w.header(t.header);
    w.str(t.child_frame_id);
    w.vec3(t.translation);
    w.quat(t.rotation);
  }
}

void encode(const String& m, Bytes& out) {
  Writer w(out);
  w.str(m.data);
}

void encode(const DiagnosticArray& m, Bytes& out) {
  Writer w(out);
  w.header(m.header);
  w.put<std::uint32_t>(static_cast<std::uint32_t>(m.status.size()));
  for (const DiagnosticStatus& d : m.status) {
    w.put<std::uint8_t>(d.level);
    w.str(d.name);
    w.str(d.message);
    w.str(d.hardware_id);
    w.put<std::uint32_t>(static_cast<std::uint32_t>(d.values.size()));
    for (const KeyValue& kv : d.values) {
      w.str(kv.key);
      w.str(kv.value);
    }
  }
}

void encode(const Clock& m, Bytes& out) {
  Writer w(out);
  w.put<std::int32_t>(m.clock.sec);
  w.put<std::uint32_t>(m.clock.nanosec);
}

bool decode(const Bytes& in, TFMessage& m) {
  Reader r(in);
  std::uint32_t n = 0;
  if (!r.encapsulationOk() || !r.get(n)) return false;
  // Each transform takes at least 4 + 4 + 5 + 5 + 56 bytes: a length beyond
  // what the sample holds is refused before anything is allocated.
  if (n > in.size() / 74) return false;
  TFMessage out;
  out.transforms.resize(n);
  for (TransformStamped& t : out.transforms) {
    if (!r.header(t.header) || !r.str(t.child_frame_id) || !r.vec3(t.translation) || !r.quat(t.rotation)) return false;
  }
  if (!r.atEndOrPadding()) return false;
  m = std::move(out);
  return true;
}

bool decode(const Bytes& in, DiagnosticArray& m) {
  Reader r(in);
  DiagnosticArray out;
  std::uint32_t n = 0;
  if (!r.encapsulationOk() || !r.header(out.header) || !r.get(n)) return false;
  // A status takes at least 1 + 3 + 3 × 5 + 4 bytes, a key-value pair 10:
  // counts beyond what the sample holds are refused before allocating.
  if (n > in.size() / 23) return false;
  out.status.resize(n);
  for (DiagnosticStatus& d : out.status) {
    std::uint32_t values = 0;
    if (!r.get(d.level) || !r.str(d.name) || !r.str(d.message) || !r.str(d.hardware_id) || !r.get(values)) return false;
    if (values > in.size() / 10) return false;
    d.values.resize(values);
    for (KeyValue& kv : d.values)
      if (!r.str(kv.key) || !r.str(kv.value)) return false;
  }
  if (!r.atEndOrPadding()) return false;
  m = std::move(out);
  return true;
}

bool decode(const Bytes& in, String& m) {
  Reader r(in);
  String out;
  if (!r.encapsulationOk() || !r.str(out.data) || !r.atEndOrPadding()) return false;
  m = std::move(out);
  return true;
}

bool decode(const Bytes& in, Twist& m) {
  Reader r(in);
  Twist t;
  if (in.size() != kHeader + 48 || !r.encapsulationOk() || !r.vec3(t.linear) || !r.vec3(t.angular)) return false;
  m = t;
  return true;
}

bool decode(const Bytes& in, Odometry& m) {
  Reader r(in);
  Odometry o;
  if (!r.encapsulationOk() || !r.header(o.header) || !r.str(o.child_frame_id) || !r.vec3(o.position) ||
      !r.quat(o.orientation) || !r.doubles(o.pose_covariance) || !r.vec3(o.twist.linear) ||
      !r.vec3(o.twist.angular) || !r.doubles(o.twist_covariance) || !r.atEnd()) {
    return false;
  }
  m = o;
  return true;
}

bool decode(const Bytes& in, PoseWithCovarianceStamped& m) {
  Reader r(in);
  PoseWithCovarianceStamped p;
  if (!r.encapsulationOk() || !r.header(p.header) || !r.vec3(p.position) || !r.quat(p.orientation) ||
      !r.doubles(p.covariance) || !r.atEnd()) {
    return false;
  }
  m = p;
  return true;
}

bool decode(const Bytes& in, PoseStamped& m) {
  Reader r(in);
  PoseStamped p;
  if (!r.encapsulationOk() || !r.header(p.header) || !r.vec3(p.position) || !r.quat(p.orientation) || !r.atEnd()) {
    return false;
  }
  m = p;
  return true;
}

bool decode(const Bytes& in, Path& m) {
  Reader r(in);
  Path out;
  std::uint32_t n = 0;
  if (!r.encapsulationOk() || !r.header(out.header) || !r.get(n)) return false;
  // Each pose takes at least 4 + 4 + 5 + 56 bytes: a length beyond what the
  // sample holds is refused before anything is allocated.
  if (n > in.size() / 69) return false;
  out.poses.resize(n);
  for (PoseStamped& p : out.poses) {
    if (!r.header(p.header) || !r.vec3(p.position) || !r.quat(p.orientation)) return false;
  }
  if (!r.atEnd()) return false;
  m = std::move(out);
  return true;
}

}  // namespace leggo::ros
