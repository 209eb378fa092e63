#pragma once
// ROS 2 message types on the wire, with no ROS 2 installed: the fields of
// geometry_msgs/Twist, sensor_msgs/Imu, sensor_msgs/JointState,
// nav_msgs/Odometry, tf2_msgs/TFMessage, std_msgs/String,
// rosgraph_msgs/Clock and diagnostic_msgs/DiagnosticArray, and their CDR encoding exactly as ROS 2 (rmw_fastrtps)
// puts it on DDS: little-endian XCDR1 with the 4-byte encapsulation header
// 00 01 00 00, each primitive aligned to its size from the end of that header.
// DDS topic and type names follow ROS 2's mangling (rt/..., pkg::msg::dds_::T_).

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace leggo::ros {

using Bytes = std::vector<std::uint8_t>;

struct Time {
  std::int32_t sec = 0;
  std::uint32_t nanosec = 0;
  static Time fromSeconds(double t);
};
struct Header {
  Time stamp;
  std::string frame_id;
};
struct Vector3 {
  double x = 0, y = 0, z = 0;
};
struct Quaternion {
  double x = 0, y = 0, z = 0, w = 1;
};
struct Twist {
  Vector3 linear, angular;
};
struct Imu {
  Header header;
  Quaternion orientation;
  std::array<double, 9> orientation_covariance{};
  Vector3 angular_velocity;
  std::array<double, 9> angular_velocity_covariance{};
  Vector3 linear_acceleration;
  std::array<double, 9> linear_acceleration_covariance{};
};
struct JointState {
  Header header;
  std::vector<std::string> name;
  std::vector<double> position, velocity, effort;
};
struct Odometry {
  Header header;
  std::string child_frame_id;
  Vector3 position;
  Quaternion orientation;
  std::array<double, 36> pose_covariance{};
  Twist twist;
  std::array<double, 36> twist_covariance{};
};

/// geometry_msgs/PoseWithCovarianceStamped: a pose in `header.frame_id` with
/// its 6 × 6 covariance, row-major over (x, y, z, rotation about x, y, z).
struct PoseWithCovarianceStamped {
  Header header;
  Vector3 position;
  Quaternion orientation;
  std::array<double, 36> covariance{};
};

/// geometry_msgs/PoseStamped: a pose in `header.frame_id`.
struct PoseStamped {
  Header header;
  Vector3 position;
  Quaternion orientation;
};
/// nav_msgs/Path: poses in `header.frame_id`, in order.
struct Path {
  Header header;
  std::vector<PoseStamped> poses;
};

/// geometry_msgs/TransformStamped: `child_frame_id`'s pose in `header.frame_id`.
struct TransformStamped {
  Header header;
  std::string child_frame_id;
  Vector3 translation;
  Quaternion rotation;
};
struct TFMessage {
  std::vector<TransformStamped> transforms;
};
struct String {
  std::string data;
};
struct Clock {
  Time clock;
};

/// diagnostic_msgs/KeyValue.
struct KeyValue {
  std::string key, value;
};
/// diagnostic_msgs/DiagnosticStatus: one component's health.
struct DiagnosticStatus {
  static constexpr std::uint8_t kOk = 0, kWarn = 1, kError = 2, kStale = 3;  ///< the `level` byte
  std::uint8_t level = kOk;
  std::string name;         ///< "leggo: leg RL", as a diagnostic aggregator groups them
  std::string message;      ///< one line for a person
  std::string hardware_id;  ///< the leg, "imu" or the robot's name
  std::vector<KeyValue> values;
};
/// diagnostic_msgs/DiagnosticArray.
struct DiagnosticArray {
  Header header;
  std::vector<DiagnosticStatus> status;
};

/// leggo_msgs/FootContacts (leggo's own, documented in docs/guide/
/// running-scenarios.md, "MCAP"): per foot, the contact detector's verdict
/// and normal force, and where a simulator has them the true ones.
struct FootContacts {
  Header header;
  std::vector<std::string> name;         ///< the feet: FL, ML, RL, FR, MR, RR
  std::vector<std::uint8_t> contact;     ///< bool: the detector has the foot down
  std::vector<double> normal_force;      ///< N, the detector's estimate from the SEA torques
  std::vector<std::uint8_t> contact_truth;  ///< bool: the simulator's contact (empty on a robot)
  std::vector<double> normal_force_truth;   ///< N, the simulator's (empty on a robot)
};

// DDS names, as ROS 2 spells them.
inline constexpr const char* kTwistType = "geometry_msgs::msg::dds_::Twist_";
inline constexpr const char* kImuType = "sensor_msgs::msg::dds_::Imu_";
inline constexpr const char* kJointStateType = "sensor_msgs::msg::dds_::JointState_";
inline constexpr const char* kOdometryType = "nav_msgs::msg::dds_::Odometry_";
inline constexpr const char* kCmdVelTopic = "rt/cmd_vel";
inline constexpr const char* kImuTopic = "rt/imu";
inline constexpr const char* kJointStatesTopic = "rt/joint_states";
inline constexpr const char* kOdomTopic = "rt/odom";  ///< the robot's own estimate
/// The simulator's body state, for scoring the estimate (no robot has it).
inline constexpr const char* kGroundTruthOdomTopic = "rt/ground_truth/odom";
inline constexpr const char* kTFMessageType = "tf2_msgs::msg::dds_::TFMessage_";
inline constexpr const char* kStringType = "std_msgs::msg::dds_::String_";
inline constexpr const char* kClockType = "rosgraph_msgs::msg::dds_::Clock_";
inline constexpr const char* kTfTopic = "rt/tf";                ///< odom → base_link, from the estimate
inline constexpr const char* kTfStaticTopic = "rt/tf_static";   ///< fixed frames (transient local)
inline constexpr const char* kRobotDescriptionTopic = "rt/robot_description";  ///< the URDF (transient local)
inline constexpr const char* kClockTopic = "rt/clock";          ///< simulated time
inline constexpr const char* kDiagnosticArrayType = "diagnostic_msgs::msg::dds_::DiagnosticArray_";
inline constexpr const char* kDiagnosticsTopic = "rt/diagnostics";  ///< per-leg health, the IMU, the robot's state
inline constexpr const char* kPoseWithCovarianceStampedType = "geometry_msgs::msg::dds_::PoseWithCovarianceStamped_";
inline constexpr const char* kSlamPoseTopic = "rt/slam/pose";
inline constexpr const char* kPoseStampedType = "geometry_msgs::msg::dds_::PoseStamped_";
inline constexpr const char* kPathType = "nav_msgs::msg::dds_::Path_";
inline constexpr const char* kGoalPoseTopic = "rt/goal_pose";  ///< a goal to walk to (rviz's 2D Goal Pose)
inline constexpr const char* kPlanTopic = "rt/plan";            ///< a path to walk (a planner's plan)  ///< a SLAM's map pose of the body, into the map -> odom transform

void encode(const Twist& m, Bytes& out);
void encode(const Imu& m, Bytes& out);
void encode(const JointState& m, Bytes& out);
void encode(const Odometry& m, Bytes& out);
void encode(const TFMessage& m, Bytes& out);
void encode(const String& m, Bytes& out);
void encode(const Clock& m, Bytes& out);
void encode(const DiagnosticArray& m, Bytes& out);
void encode(const FootContacts& m, Bytes& out);
void encode(const PoseWithCovarianceStamped& m, Bytes& out);
void encode(const PoseStamped& m, Bytes& out);
void encode(const Path& m, Bytes& out);

/// The ROS 2 message definition of a type ("geometry_msgs/msg/Twist"), as
/// rosbag2 embeds it in an MCAP schema (encoding "ros2msg"): its own .msg
/// text, then each type it uses under a line of 80 '=' and "MSG: pkg/Type".
/// Empty for a type leggo does not write.
std::string messageDefinition(const std::string& type);

/// False (and `m` untouched) for a sample of the wrong size or encapsulation.
bool decode(const Bytes& in, Twist& m);
bool decode(const Bytes& in, Odometry& m);
bool decode(const Bytes& in, TFMessage& m);
bool decode(const Bytes& in, String& m);
bool decode(const Bytes& in, DiagnosticArray& m);
bool decode(const Bytes& in, PoseWithCovarianceStamped& m);
bool decode(const Bytes& in, PoseStamped& m);
bool decode(const Bytes& in, Path& m);

}  // namespace leggo::ros
