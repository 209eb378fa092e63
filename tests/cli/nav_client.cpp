// A navigation stack's side of `leggo serve`, written without leggo: its own
// CDR encoding of the ROS 2 messages (from their .msg definitions) and
// Fast-DDS's own API, nothing of leggo's bridge or message code. It stands
// in for Nav2 and a lidar SLAM (tests/cli/serve_nav.cmake):
//   - once odometry arrives, it publishes a plan on rt/plan (nav_msgs/Path,
//     frame map): 2 m straight, then a bend to (3.6, 1.2) m;
//   - every second, a pose on rt/slam/pose (PoseWithCovarianceStamped):
//     where the odometry says the robot is, stamped with the odometry's
//     stamp (the robot's clock), 1 cm of noise; and, in turn, one with a
//     NaN, one stamped a minute ahead, and one 10 m off;
//   - it prints the last odometry: "last odometry x X y Y", then copies its
//     standard input to its output until it closes (the test pipes serve's
//     summary through it).
// Usage: nav_client DOMAIN SECONDS
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/TopicDataType.hpp>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>
#include <thread>
#include <vector>

namespace fdds = eprosima::fastdds::dds;
using Bytes = std::vector<std::uint8_t>;

namespace {

// CDR, little endian, with its 4-byte encapsulation header; alignment counts
// from after the header.
class Writer {
 public:
  Writer() : bytes_{0x00, 0x01, 0x00, 0x00} {}
  void u32(std::uint32_t v) { put(&v, 4); }
  void i32(std::int32_t v) { put(&v, 4); }
  void f64(double v) { put(&v, 8); }
  void text(const std::string& s) {
    u32(static_cast<std::uint32_t>(s.size() + 1));
    bytes_.insert(bytes_.end(), s.begin(), s.end());
    bytes_.push_back(0);
  }
  void header(double stamp, const std::string& frame) {
    const double sec = std::floor(stamp);
    i32(static_cast<std::int32_t>(sec));
    u32(static_cast<std::uint32_t>(std::lround((stamp - sec) * 1e9)));
    text(frame);
  }
  void pose(double x, double y, double yaw) {
    for (double v : {x, y, 0.0, 0.0, 0.0, std::sin(0.5 * yaw), std::cos(0.5 * yaw)}) f64(v);
  }
  Bytes take() { return std::move(bytes_); }

 private:
  void put(const void* v, std::size_t n) {
    while ((bytes_.size() - 4) % n != 0) bytes_.push_back(0);
    const auto* p = static_cast<const std::uint8_t*>(v);
    bytes_.insert(bytes_.end(), p, p + n);
  }
  Bytes bytes_;
};

class Reader {
 public:
  explicit Reader(const Bytes& b) : bytes_(b) {}
  bool ok() const { return ok_; }
  std::uint32_t u32() { std::uint32_t v = 0; get(&v, 4); return v; }
  std::int32_t i32() { std::int32_t v = 0; get(&v, 4); return v; }
  double f64() { double v = 0; get(&v, 8); return v; }
  void text() {
    const std::uint32_t n = u32();
    if (at_ + n > bytes_.size()) ok_ = false;
    else at_ += n;
  }

 private:
  void get(void* v, std::size_t n) {
    while ((at_ - 4) % n != 0) ++at_;
    if (at_ + n > bytes_.size()) {
      ok_ = false;
      return;
    }
    std::memcpy(v, bytes_.data() + at_, n);
    at_ += n;
  }
  const Bytes& bytes_;
  std::size_t at_ = 4;
  bool ok_ = true;
};

// Samples are their CDR bytes.
class BytesType : public fdds::TopicDataType {
 public:
  explicit BytesType(const char* name) {
    setName(name);
    m_typeSize = 1u << 16;
    m_isGetKeyDefined = false;
  }
  bool serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) override {
    const auto* b = static_cast<const Bytes*>(data);
    if (b->size() > payload->max_size) return false;
    std::memcpy(payload->data, b->data(), b->size());
    payload->length = static_cast<std::uint32_t>(b->size());
    payload->encapsulation = CDR_LE;
    return true;
  }
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    static_cast<Bytes*>(data)->assign(payload->data, payload->data + payload->length);
    return true;
  }
  std::function<std::uint32_t()> getSerializedSizeProvider(void* data) override {
    return [data] { return static_cast<std::uint32_t>(static_cast<Bytes*>(data)->size()); };
  }
  void* createData() override { return new Bytes(); }
  void deleteData(void* data) override { delete static_cast<Bytes*>(data); }
  bool getKey(void*, eprosima::fastrtps::rtps::InstanceHandle_t*, bool) override { return false; }
};

struct Odometry {
  bool have = false;
  double stamp = 0.0, x = 0.0, y = 0.0, yaw = 0.0;
};

// nav_msgs/Odometry: header, child_frame_id, pose (position, orientation, covariance), twist.
Odometry decodeOdometry(const Bytes& b) {
  Reader r(b);
  Odometry o;
  const double sec = r.i32();
  o.stamp = sec + 1e-9 * r.u32();
  r.text();  // frame_id
  r.text();  // child_frame_id
  o.x = r.f64();
  o.y = r.f64();
  r.f64();
  const double qx = r.f64(), qy = r.f64(), qz = r.f64(), qw = r.f64();
  o.yaw = std::atan2(2.0 * (qw * qz + qx * qy), 1.0 - 2.0 * (qy * qy + qz * qz));
  o.have = r.ok();
  return o;
}

Bytes plan(double stamp) {
  std::vector<std::pair<double, double>> points;
  for (int i = 0; i <= 10; ++i) points.emplace_back(0.2 * i, 0.0);
  for (int i = 1; i <= 8; ++i) points.emplace_back(2.0 + 0.2 * i, 0.15 * i);
  Writer w;
  w.header(stamp, "map");
  w.u32(static_cast<std::uint32_t>(points.size()));
  for (std::size_t i = 0; i < points.size(); ++i) {
    w.header(stamp, "map");
    const std::size_t j = i + 1 < points.size() ? i + 1 : i, k = i + 1 < points.size() ? i : i - 1;
    const double yaw = std::atan2(points[j].second - points[k].second, points[j].first - points[k].first);
    w.pose(points[i].first, points[i].second, yaw);
  }
  return w.take();
}

Bytes slamPose(double stamp, double x, double y, double yaw, double variance) {
  Writer w;
  w.header(stamp, "map");
  w.pose(x, y, yaw);
  for (int i = 0; i < 36; ++i) w.f64(i % 7 == 0 ? variance : 0.0);
  return w.take();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: nav_client DOMAIN SECONDS\n");
    return 2;
  }
  const int domain = std::atoi(argv[1]);
  const double seconds = std::atof(argv[2]);
  // Loopback only, discovery by unicast, as leggo serve's default.
  fdds::DomainParticipantQos qos = fdds::PARTICIPANT_QOS_DEFAULT;
  qos.name("nav_client");
  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  udp->interfaceWhiteList.emplace_back("127.0.0.1");
  udp->maxInitialPeersRange = 32;
  qos.transport().user_transports.push_back(udp);
  qos.transport().use_builtin_transports = false;
  eprosima::fastrtps::rtps::Locator_t peer;
  peer.kind = LOCATOR_KIND_UDPv4;
  eprosima::fastrtps::rtps::IPLocator::setIPv4(peer, 127, 0, 0, 1);
  qos.wire_protocol().builtin.initialPeersList.push_back(peer);
  fdds::DomainParticipant* participant = fdds::DomainParticipantFactory::get_instance()->create_participant(static_cast<fdds::DomainId_t>(domain), qos);
  if (participant == nullptr) return 1;
  const char* path_type = "nav_msgs::msg::dds_::Path_";
  const char* pose_type = "geometry_msgs::msg::dds_::PoseWithCovarianceStamped_";
  const char* odom_type = "nav_msgs::msg::dds_::Odometry_";
  for (const char* type : {path_type, pose_type, odom_type}) fdds::TypeSupport(new BytesType(type)).register_type(participant);
  fdds::Publisher* publisher = participant->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  fdds::Subscriber* subscriber = participant->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  fdds::DataWriterQos wq = fdds::DATAWRITER_QOS_DEFAULT;
  wq.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  wq.durability().kind = fdds::VOLATILE_DURABILITY_QOS;
  fdds::DataReaderQos rq = fdds::DATAREADER_QOS_DEFAULT;
  rq.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  fdds::DataWriter* plan_writer =
      publisher->create_datawriter(participant->create_topic("rt/plan", path_type, fdds::TOPIC_QOS_DEFAULT), wq);
  fdds::DataWriter* pose_writer =
      publisher->create_datawriter(participant->create_topic("rt/slam/pose", pose_type, fdds::TOPIC_QOS_DEFAULT), wq);
  fdds::DataReader* odom_reader =
      subscriber->create_datareader(participant->create_topic("rt/odom", odom_type, fdds::TOPIC_QOS_DEFAULT), rq);
  if (plan_writer == nullptr || pose_writer == nullptr || odom_reader == nullptr) return 1;

  const auto start = std::chrono::steady_clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  Odometry odom;
  double next_pose = 0.0, plan_sent = -1.0;
  int pose_count = 0, bad_sent = 0;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  while (elapsed() < seconds) {
    Bytes sample;
    fdds::SampleInfo info;
    while (odom_reader->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      const Odometry o = decodeOdometry(sample);
      if (o.have) odom = o;
    }
    // The plan once odometry flows (the robot is up), again every 5 s until
    // the robot has clearly set off (a reliable writer's first sample may go
    // before the match).
    if (odom.have && (plan_sent < 0.0 || (elapsed() - plan_sent > 5.0 && odom.x < 0.3))) {
      Bytes p = plan(odom.stamp);
      plan_writer->write(&p);
      plan_sent = elapsed();
    }
    if (odom.have && elapsed() >= next_pose) {
      next_pose = elapsed() + 1.0;
      ++pose_count;
      Bytes p;
      const double noise = 0.01 * std::sin(1.7 * pose_count);  // m
      // Every fourth pose is a bad one: a NaN, a minute ahead, 10 m off, in turn.
      if (pose_count % 4 == 0) {
        const int which = bad_sent++ % 3;
        p = which == 0   ? slamPose(odom.stamp, nan, odom.y, odom.yaw, 1e-4)
            : which == 1 ? slamPose(odom.stamp + 60.0, odom.x, odom.y, odom.yaw, 1e-4)
                         : slamPose(odom.stamp, odom.x + 10.0, odom.y, odom.yaw, 1e-4);
      } else {
        p = slamPose(odom.stamp, odom.x + noise, odom.y - noise, odom.yaw, 1e-4);
      }
      pose_writer->write(&p);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  std::printf("nav_client: %d poses sent (%d bad); last odometry x %.3f m y %.3f m\n", pose_count, bad_sent, odom.x,
              odom.y);
  // What came down the pipe (leggo serve's summary, in the test), once it closes.
  char buffer[4096];
  std::size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, stdin)) > 0) std::fwrite(buffer, 1, n, stdout);
  participant->delete_contained_entities();
  fdds::DomainParticipantFactory::get_instance()->delete_participant(participant);
  return odom.have ? 0 : 1;
}
