#include "leggo/runtime/dds_bridge.hpp"
#include "leggo/runtime/command_arbiter.hpp"

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/TopicDataType.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>

#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <mutex>
#include <set>
#include <string>
#include <stdexcept>

namespace leggo::runtime {
namespace {

namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::rtps::SerializedPayload_t;

// After a reader joins rt/tf_static or rt/robot_description: when (s) their
// latched samples go out again (DdsBridge::relatchForNewReaders).
constexpr std::array<double, 4> kRelatchDelays{0.5, 2.0, 5.0, 10.0};

// Type support for bytes already in CDR (ros_messages.cpp makes them): the
// payload is the sample itself, encapsulation header included.
class CdrBytesType : public dds::TopicDataType {
 public:
  CdrBytesType(const char* name, std::uint32_t max_size) {
    setName(name);
    m_typeSize = max_size;
    m_isGetKeyDefined = false;
  }
  bool serialize(void* data, SerializedPayload_t* payload) override {
    const auto* bytes = static_cast<const ros::Bytes*>(data);
    if (bytes->size() > payload->max_size || bytes->size() < 4) return false;
    std::memcpy(payload->data, bytes->data(), bytes->size());
    payload->length = static_cast<uint32_t>(bytes->size());
    payload->encapsulation = (*bytes)[1] == 0x01 ? CDR_LE : CDR_BE;
    return true;
  }
  bool deserialize(SerializedPayload_t* payload, void* data) override {
    auto* bytes = static_cast<ros::Bytes*>(data);
    bytes->assign(payload->data, payload->data + payload->length);
    return true;
  }
  std::function<uint32_t()> getSerializedSizeProvider(void* data) override {
    return [data]() { return static_cast<uint32_t>(static_cast<const ros::Bytes*>(data)->size()); };
  }
  void* createData() override { return new ros::Bytes(); }
  void deleteData(void* data) override { delete static_cast<ros::Bytes*>(data); }
  bool getKey(void*, eprosima::fastrtps::rtps::InstanceHandle_t*, bool) override { return false; }
};

}  // namespace

struct DdsBridge::Impl : public dds::DataReaderListener {
  dds::DomainParticipant* participant = nullptr;
  dds::Publisher* publisher = nullptr;
  dds::Subscriber* subscriber = nullptr;
  dds::DataWriter* cmd_writer = nullptr;
  dds::DataWriter* odom_writer = nullptr;
  dds::DataWriter* truth_writer = nullptr;
  dds::DataWriter* joints_writer = nullptr;
  dds::DataWriter* imu_writer = nullptr;
  dds::DataWriter* tf_writer = nullptr;
  dds::DataWriter* tf_static_writer = nullptr;
  dds::DataWriter* description_writer = nullptr;
  dds::DataWriter* clock_writer = nullptr;
  dds::DataWriter* diagnostics_writer = nullptr;
  dds::DataWriter* pose_writer = nullptr;   // operator: a SLAM's poses (tests, a stand-in SLAM)
  dds::DataWriter* goal_writer = nullptr;   // operator: a goal, a plan (tests, a stand-in planner)
  dds::DataWriter* plan_writer = nullptr;
  dds::DataReader* reader = nullptr;
  dds::DataReader* pose_reader = nullptr;   // robot: rt/slam/pose
  dds::DataReader* goal_reader = nullptr;   // robot: rt/goal_pose
  dds::DataReader* plan_reader = nullptr;   // robot: rt/plan
  dds::DataReader* tf_reader = nullptr;           // operator: what a ROS tool would see
  dds::DataReader* tf_static_reader = nullptr;
  dds::DataReader* description_reader = nullptr;
  dds::DataReader* diagnostics_reader = nullptr;
  BridgeRole role = BridgeRole::Robot;

  mutable std::mutex mutex;
  bool have_command = false, have_odom = false;
  std::chrono::steady_clock::time_point command_time;
  ros::Twist command;
  ros::Odometry odom;
  ros::TFMessage tf, tf_static;
  ros::String description;
  ros::DiagnosticArray diagnostics;
  ros::PoseWithCovarianceStamped pose;
  bool have_pose = false;
  ros::PoseStamped goal;
  ros::Path plan;
  bool have_goal = false, have_plan = false;
  bool have_tf = false, have_tf_static = false, have_description = false, have_diagnostics = false;
  BridgeCounters counts;  // guarded by mutex
  CommandArbiter arbiter{0.5};
  CommandLimits command_limits;
  ros::Bytes scratch;

  // Latched samples sent again after a reader joins: Fast-DDS 2.9 now and
  // then never hands a late-joining reader the sample a transient-local
  // writer holds (eProsima/Fast-DDS#3822; on a loaded 2-core machine, 3 of
  // 300 late joins went 12 s without rt/tf_static or rt/robot_description
  // while rt/tf, written live, arrived; 0 of 200 with the samples sent
  // again). A live write reaches every matched reader, so each join is
  // answered by the same samples again, a few times, until discovery has
  // surely finished on both sides.
  ros::Bytes static_bytes, description_bytes;
  std::int32_t latched_joins = 0;  // readers matched so far by the two latched writers
  std::chrono::steady_clock::time_point joined_at;
  std::size_t relatches_sent = kRelatchDelays.size();  // none due before the first join

  std::set<std::string> registered;  // a type is registered once, whatever its topics

  dds::Topic* topic(const char* name, const char* type) {
    if (registered.insert(type).second) {
      // The largest message of a type: a JointState of 18 joints is under
      // 1 kB; a String carries the URDF (13 kB for Bruce).
      // A Path of 4096 poses (the controller's capacity) is about 330 kB.
      const std::uint32_t max_size = std::strcmp(type, ros::kStringType) == 0 ? 262144u
                                     : std::strcmp(type, ros::kPathType) == 0 ? 1048576u
                                                                              : 8192u;
      dds::TypeSupport support(new CdrBytesType(type, max_size));
      support.register_type(participant);
    }
    return participant->create_topic(name, type, dds::TOPIC_QOS_DEFAULT);
  }

  // ROS 2's QoS profiles: the default (reliable, volatile, keep last 10);
  // latched (reliable, transient local, keep last 1: tf_static and
  // robot_description, which a late subscriber still gets); clock (best
  // effort, keep last 1).
  enum class Profile { Default, Latched, Clock };

  dds::DataWriter* writer(const char* name, const char* type, Profile profile = Profile::Default) {
    dds::DataWriterQos qos = dds::DATAWRITER_QOS_DEFAULT;
    qos.reliability().kind = profile == Profile::Clock ? dds::BEST_EFFORT_RELIABILITY_QOS : dds::RELIABLE_RELIABILITY_QOS;
    qos.durability().kind = profile == Profile::Latched ? dds::TRANSIENT_LOCAL_DURABILITY_QOS : dds::VOLATILE_DURABILITY_QOS;
    qos.history().kind = dds::KEEP_LAST_HISTORY_QOS;
    qos.history().depth = profile == Profile::Default ? 10 : 1;
    return publisher->create_datawriter(topic(name, type), qos);
  }

  dds::DataReader* readerFor(const char* name, const char* type, Profile profile = Profile::Default) {
    dds::DataReaderQos qos = dds::DATAREADER_QOS_DEFAULT;
    qos.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;  // explicit: 2.9 defaults to best effort
    qos.durability().kind = profile == Profile::Latched ? dds::TRANSIENT_LOCAL_DURABILITY_QOS : dds::VOLATILE_DURABILITY_QOS;
    qos.history().kind = dds::KEEP_LAST_HISTORY_QOS;
    qos.history().depth = profile == Profile::Default ? 10 : 1;
    return subscriber->create_datareader(topic(name, type), qos, this);
  }

  void on_data_available(dds::DataReader* r) override {
    dds::SampleInfo info;
    ros::Bytes bytes;
    while (r->take_next_sample(&bytes, &info) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      std::lock_guard<std::mutex> lock(mutex);
      // The operator also watches what a ROS tool would draw (not counted).
      if (r == tf_reader || r == tf_static_reader) {
        ros::TFMessage m;
        if (!ros::decode(bytes, m)) continue;
        if (r == tf_reader) {
          tf = m;
          have_tf = true;
        } else {
          tf_static = m;
          have_tf_static = true;
          ++counts.latched_received;
        }
        continue;
      }
      if (r == description_reader) {
        if (ros::decode(bytes, description)) have_description = true;
        ++counts.latched_received;
        continue;
      }
      if (r == diagnostics_reader) {
        if (ros::decode(bytes, diagnostics)) have_diagnostics = true;
        continue;
      }
      if (r == goal_reader || r == plan_reader) {  // decoded here, judged by the path follower
        ++counts.path_received;
        const bool ok = r == goal_reader ? ros::decode(bytes, goal) : ros::decode(bytes, plan);
        if (!ok) {
          ++counts.path_malformed;
        } else {
          (r == goal_reader ? have_goal : have_plan) = true;
          (r == goal_reader ? have_plan : have_goal) = false;  // the newer of the two counts
        }
        continue;
      }
      if (r == pose_reader) {  // decoded here, judged by the controller (map_localizer.hpp)
        ++counts.slam_received;
        if (ros::decode(bytes, pose)) {
          have_pose = true;
        } else {
          ++counts.slam_malformed;
        }
        continue;
      }
      ++counts.received;
      // The robot listens for commands, the operator for odometry.
      if (role == BridgeRole::Robot) {
        keepCommand(bytes, info);
      } else if (ros::Odometry m; ros::decode(bytes, m)) {
        odom = m;
        have_odom = true;
        ++counts.accepted;
      } else {
        ++counts.malformed;
      }
    }
  }

  // Decode, validate, arbitrate, and only then replace the latest command.
  void keepCommand(const ros::Bytes& bytes, const dds::SampleInfo& info) {
    ros::Twist m;
    if (!ros::decode(bytes, m)) {
      ++counts.malformed;
      return;
    }
    for (double v : {m.linear.x, m.linear.y, m.linear.z, m.angular.x, m.angular.y, m.angular.z}) {
      if (!std::isfinite(v)) {
        ++counts.invalid;
        return;
      }
    }
    if (isAbsurdCommand({m.linear.x, m.linear.y, m.angular.z}, command_limits)) {
      ++counts.absurd;
      return;
    }
    const auto now = std::chrono::steady_clock::now();
    WriterId writer{};  // the writer's GUID: the 16 octets of its instance handle
    for (std::size_t i = 0; i < writer.size(); ++i) writer[i] = info.publication_handle.value[i];
    if (!arbiter.offer(writer, std::chrono::duration<double>(now.time_since_epoch()).count())) return;
    command = m;
    have_command = true;
    command_time = now;
  }

  void send(dds::DataWriter* w, ros::Bytes& bytes) {
    if (w != nullptr) w->write(&bytes);
  }
};

DdsBridge::DdsBridge(BridgeRole role, const DdsOptions& options) : impl_(std::make_unique<Impl>()) {
  impl_->role = role;
  impl_->arbiter = CommandArbiter(options.takeover_after);
  impl_->command_limits = options.command_limits;
  dds::DomainParticipantQos qos = dds::PARTICIPANT_QOS_DEFAULT;
  qos.name("leggo");
  if (options.localhost_only) {
    // Only UDPv4 on the loopback interface; discovery by unicast to 127.0.0.1.
    auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
    udp->interfaceWhiteList.emplace_back("127.0.0.1");
    // Unicast discovery probes this many participant ids per peer address:
    // Fast-DDS's default of 4 misses the fifth participant on the machine (a
    // second teleop, an rviz bridge, or the participants of earlier tests in
    // one process). Loopback announcements to 32 ports cost nothing.
    udp->maxInitialPeersRange = 32;
    qos.transport().user_transports.push_back(udp);
    qos.transport().use_builtin_transports = false;
    eprosima::fastrtps::rtps::Locator_t peer;
    peer.kind = LOCATOR_KIND_UDPv4;
    eprosima::fastrtps::rtps::IPLocator::setIPv4(peer, 127, 0, 0, 1);
    qos.wire_protocol().builtin.initialPeersList.push_back(peer);
  }
  impl_->participant = dds::DomainParticipantFactory::get_instance()->create_participant(
      static_cast<dds::DomainId_t>(options.domain), qos);
  if (impl_->participant == nullptr) throw std::runtime_error("Fast-DDS: cannot create the participant");
  impl_->publisher = impl_->participant->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
  impl_->subscriber = impl_->participant->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
  if (role == BridgeRole::Robot) {
    impl_->odom_writer = impl_->writer(ros::kOdomTopic, ros::kOdometryType);
    impl_->truth_writer = impl_->writer(ros::kGroundTruthOdomTopic, ros::kOdometryType);
    impl_->joints_writer = impl_->writer(ros::kJointStatesTopic, ros::kJointStateType);
    impl_->imu_writer = impl_->writer(ros::kImuTopic, ros::kImuType);
    impl_->tf_writer = impl_->writer(ros::kTfTopic, ros::kTFMessageType);
    impl_->tf_static_writer = impl_->writer(ros::kTfStaticTopic, ros::kTFMessageType, Impl::Profile::Latched);
    impl_->description_writer = impl_->writer(ros::kRobotDescriptionTopic, ros::kStringType, Impl::Profile::Latched);
    impl_->clock_writer = impl_->writer(ros::kClockTopic, ros::kClockType, Impl::Profile::Clock);
    impl_->diagnostics_writer = impl_->writer(ros::kDiagnosticsTopic, ros::kDiagnosticArrayType);
    impl_->reader = impl_->readerFor(ros::kCmdVelTopic, ros::kTwistType);
    impl_->pose_reader = impl_->readerFor(ros::kSlamPoseTopic, ros::kPoseWithCovarianceStampedType);
    impl_->goal_reader = impl_->readerFor(ros::kGoalPoseTopic, ros::kPoseStampedType);
    impl_->plan_reader = impl_->readerFor(ros::kPlanTopic, ros::kPathType);
  } else {
    impl_->cmd_writer = impl_->writer(ros::kCmdVelTopic, ros::kTwistType);
    impl_->pose_writer = impl_->writer(ros::kSlamPoseTopic, ros::kPoseWithCovarianceStampedType);
    impl_->goal_writer = impl_->writer(ros::kGoalPoseTopic, ros::kPoseStampedType);
    impl_->plan_writer = impl_->writer(ros::kPlanTopic, ros::kPathType);
    impl_->reader = impl_->readerFor(ros::kOdomTopic, ros::kOdometryType);
    impl_->tf_reader = impl_->readerFor(ros::kTfTopic, ros::kTFMessageType);
    impl_->tf_static_reader = impl_->readerFor(ros::kTfStaticTopic, ros::kTFMessageType, Impl::Profile::Latched);
    impl_->description_reader = impl_->readerFor(ros::kRobotDescriptionTopic, ros::kStringType, Impl::Profile::Latched);
    impl_->diagnostics_reader = impl_->readerFor(ros::kDiagnosticsTopic, ros::kDiagnosticArrayType);
  }
  if (impl_->reader == nullptr) throw std::runtime_error("Fast-DDS: cannot create the data reader");
}

DdsBridge::~DdsBridge() {
  if (impl_->participant != nullptr) {
    impl_->participant->delete_contained_entities();
    dds::DomainParticipantFactory::get_instance()->delete_participant(impl_->participant);
  }
}

void DdsBridge::publish(const ros::Twist& m) {
  ros::encode(m, impl_->scratch);
  impl_->send(impl_->cmd_writer, impl_->scratch);
}
void DdsBridge::publish(const ros::Odometry& m) {
  ros::encode(m, impl_->scratch);
  impl_->send(impl_->odom_writer, impl_->scratch);
}
void DdsBridge::publishGroundTruth(const ros::Odometry& m) {
  ros::encode(m, impl_->scratch);
  impl_->send(impl_->truth_writer, impl_->scratch);
}
void DdsBridge::publish(const ros::JointState& m) {
  ros::encode(m, impl_->scratch);
  impl_->send(impl_->joints_writer, impl_->scratch);
}
void DdsBridge::publish(const ros::Imu& m) {
  ros::encode(m, impl_->scratch);
  impl_->send(impl_->imu_writer, impl_->scratch);
}
void DdsBridge::publish(const ros::TFMessage& m) {
  ros::encode(m, impl_->scratch);
  impl_->send(impl_->tf_writer, impl_->scratch);
}
void DdsBridge::publishStatic(const ros::TFMessage& m) {
  ros::encode(m, impl_->static_bytes);
  impl_->send(impl_->tf_static_writer, impl_->static_bytes);
}
void DdsBridge::publishRobotDescription(const std::string& urdf) {
  ros::encode(ros::String{urdf}, impl_->description_bytes);
  impl_->send(impl_->description_writer, impl_->description_bytes);
}

void DdsBridge::relatchForNewReaders() {
  std::int32_t joins = 0;
  for (dds::DataWriter* w : {impl_->tf_static_writer, impl_->description_writer}) {
    dds::PublicationMatchedStatus status;
    if (w != nullptr && w->get_publication_matched_status(status) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK)
      joins += status.total_count;
  }
  const auto now = std::chrono::steady_clock::now();
  if (joins > impl_->latched_joins) {  // a new reader: start over
    impl_->latched_joins = joins;
    impl_->joined_at = now;
    impl_->relatches_sent = 0;
  }
  if (impl_->relatches_sent == kRelatchDelays.size()) return;
  if (std::chrono::duration<double>(now - impl_->joined_at).count() < kRelatchDelays[impl_->relatches_sent]) return;
  ++impl_->relatches_sent;
  if (!impl_->static_bytes.empty()) impl_->send(impl_->tf_static_writer, impl_->static_bytes);
  if (!impl_->description_bytes.empty()) impl_->send(impl_->description_writer, impl_->description_bytes);
}
void DdsBridge::publish(const ros::Clock& m) {
  ros::encode(m, impl_->scratch);
  impl_->send(impl_->clock_writer, impl_->scratch);
}
void DdsBridge::publish(const ros::DiagnosticArray& m) {
  ros::encode(m, impl_->scratch);
  impl_->send(impl_->diagnostics_writer, impl_->scratch);
}
void DdsBridge::publish(const ros::PoseWithCovarianceStamped& m) {
  ros::encode(m, impl_->scratch);
  impl_->send(impl_->pose_writer, impl_->scratch);
}
void DdsBridge::publish(const ros::PoseStamped& m) {
  ros::encode(m, impl_->scratch);
  impl_->send(impl_->goal_writer, impl_->scratch);
}
void DdsBridge::publish(const ros::Path& m) {
  ros::encode(m, impl_->scratch);
  impl_->send(impl_->plan_writer, impl_->scratch);
}
void DdsBridge::publishRawPose(const ros::Bytes& bytes) {
  ros::Bytes copy = bytes;
  impl_->send(impl_->pose_writer, copy);
}
void DdsBridge::publishRawCommand(const ros::Bytes& bytes) {
  ros::Bytes copy = bytes;
  impl_->send(impl_->cmd_writer, copy);
}

bool DdsBridge::takeCommand(ros::Twist& out, double* age_s) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  if (!impl_->have_command) return false;
  out = impl_->command;
  if (age_s != nullptr) {
    *age_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - impl_->command_time).count();
  }
  impl_->have_command = false;
  return true;
}

bool DdsBridge::takePose(ros::PoseWithCovarianceStamped& out) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  if (!impl_->have_pose) return false;
  out = impl_->pose;
  impl_->have_pose = false;
  return true;
}

PathRequest DdsBridge::takePathRequest(ros::PoseStamped& goal, ros::Path& plan) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  if (impl_->have_plan) {
    std::swap(plan.poses, impl_->plan.poses);  // no copy, no allocation on the taker's side
    plan.header = impl_->plan.header;
    impl_->have_plan = false;
    return PathRequest::Plan;
  }
  if (impl_->have_goal) {
    goal = impl_->goal;
    impl_->have_goal = false;
    return PathRequest::Goal;
  }
  return PathRequest::None;
}

bool DdsBridge::latestOdometry(ros::Odometry& out) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  if (!impl_->have_odom) return false;
  out = impl_->odom;
  return true;
}

bool DdsBridge::latestTransforms(ros::TFMessage& dynamic, ros::TFMessage& fixed) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  if (!impl_->have_tf || !impl_->have_tf_static) return false;
  dynamic = impl_->tf;
  fixed = impl_->tf_static;
  return true;
}

bool DdsBridge::robotDescription(std::string& urdf) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  if (!impl_->have_description) return false;
  urdf = impl_->description.data;
  return true;
}

bool DdsBridge::latestDiagnostics(ros::DiagnosticArray& out) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  if (!impl_->have_diagnostics) return false;
  out = impl_->diagnostics;
  return true;
}

BridgeCounters DdsBridge::counters() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  BridgeCounters c = impl_->counts;
  const ArbiterCounters& a = impl_->arbiter.counters();
  if (impl_->role == BridgeRole::Robot) c.accepted = a.accepted;
  c.other_writer = a.other_writer;
  c.handovers = a.handovers;
  c.writers = a.writers_seen;
  return c;
}

int DdsBridge::matched() const {
  int n = 0;
  dds::SubscriptionMatchedStatus sub;
  if (impl_->reader != nullptr && impl_->reader->get_subscription_matched_status(sub) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK)
    n += sub.current_count;
  for (dds::DataWriter* w : {impl_->cmd_writer, impl_->odom_writer}) {
    dds::PublicationMatchedStatus pub;
    if (w != nullptr && w->get_publication_matched_status(pub) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK)
      n += pub.current_count;
  }
  return n;
}

}  // namespace leggo::runtime
