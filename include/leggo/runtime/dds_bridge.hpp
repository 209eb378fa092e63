#pragma once
// The autonomy computer's interface over Fast-DDS 2.9, speaking ROS 2's
// wire types with no ROS 2 installed: topics rt/cmd_vel (Twist), rt/odom
// (Odometry: the robot's state estimate), rt/ground_truth/odom (Odometry:
// the simulator's truth, for scoring it), rt/joint_states (JointState),
// rt/imu (Imu), rt/tf (odom → base_link from the estimate; and map → odom
// once the controller has a map pose), rt/tf_static and
// rt/robot_description (latched: the fixed frames and the URDF), rt/clock
// (simulated time), rt/diagnostics (DiagnosticArray: per-leg health, the
// IMU, the robot's state); in, rt/slam/pose (PoseWithCovarianceStamped: a
// SLAM's pose of the body in its map, for the map → odom transform), and
// rt/goal_pose (PoseStamped) and rt/plan (Path) to walk, with ROS 2's type
// names and CDR bytes (ros_messages.hpp), and ROS 2's default QoS (reliable,
// volatile, keep last 10). Localhost only by default (ROS_LOCALHOST_ONLY=1):
// the participant uses UDPv4 whitelisted to 127.0.0.1 and finds its peers by
// unicast there. Several cmd_vel writers are arbitrated: the first active one
// owns the topic until silent for takeover_after (command_arbiter.hpp).
// Fast-DDS headers stay out of this header (pimpl).

#include <cstdint>
#include <limits>
#include <memory>
#include <string>

#include "leggo/runtime/command_guard.hpp"
#include "leggo/ros/ros_messages.hpp"

namespace leggo::runtime {

struct DdsOptions {
  int domain = 0;
  bool localhost_only = true;
  /// s of silence before another cmd_vel writer may take over (robot role;
  /// `leggo serve` takes it from the controller file's runtime.takeover_after).
  double takeover_after = 0.0;
  /// Robot role: cmd_vel samples beyond kAbsurdCommandFactor × these limits
  /// (command_guard.hpp) are rejected in the listener, like NaN, so that they
  /// never replace a good command (`leggo serve`: the controller file's
  /// runtime limits; unlimited by default).
  CommandLimits command_limits{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), 0.0};
};

enum class BridgeRole : unsigned char {
  Robot,     ///< subscribes cmd_vel, slam/pose, goal_pose and plan; publishes odom, ground_truth/odom, joint_states, imu, tf, tf_static,
             ///< robot_description, clock, diagnostics
  Operator,  ///< publishes cmd_vel, slam/pose, goal_pose and plan; subscribes odom, tf, tf_static, robot_description, diagnostics (teleop, tests)
};

/// What arrived on the topic the bridge listens to (cmd_vel for the robot,
/// odom for the operator), every sample counted where the listener saw it.
struct BridgeCounters {
  std::uint64_t received = 0;      ///< every sample that arrived
  std::uint64_t accepted = 0;      ///< kept as the latest valid sample
  std::uint64_t malformed = 0;     ///< did not decode (wrong size, encapsulation, ...)
  std::uint64_t invalid = 0;       ///< decoded, but NaN or infinite (cmd_vel)
  std::uint64_t absurd = 0;        ///< decoded, but beyond kAbsurdCommandFactor × the limits (cmd_vel)
  std::uint64_t other_writer = 0;  ///< valid, but another writer owns cmd_vel (CommandArbiter)
  std::uint64_t handovers = 0;     ///< cmd_vel ownership moved to another writer
  std::uint64_t writers = 0;       ///< distinct writers of valid cmd_vel samples (up to 16)
  std::uint64_t slam_received = 0;   ///< rt/slam/pose samples that arrived (robot role)
  std::uint64_t slam_malformed = 0;  ///< of those, the ones that did not decode
  std::uint64_t path_received = 0;   ///< rt/goal_pose and rt/plan samples that arrived (robot role)
  std::uint64_t path_malformed = 0;  ///< of those, the ones that did not decode
  std::uint64_t latched_received = 0;  ///< rt/tf_static and rt/robot_description samples (operator role)
};

/// What takePathRequest() found.
enum class PathRequest { None, Goal, Plan };

class DdsBridge {
 public:
  /// Throws std::runtime_error when DDS cannot be set up.
  DdsBridge(BridgeRole role, const DdsOptions& options);
  ~DdsBridge();
  DdsBridge(const DdsBridge&) = delete;
  DdsBridge& operator=(const DdsBridge&) = delete;

  void publish(const ros::Twist& m);
  void publish(const ros::Odometry& m);  ///< the robot's estimate, on rt/odom
  void publishGroundTruth(const ros::Odometry& m);  ///< the simulator's truth, on rt/ground_truth/odom
  void publish(const ros::JointState& m);
  void publish(const ros::Imu& m);
  void publish(const ros::TFMessage& m);            ///< on rt/tf
  void publishStatic(const ros::TFMessage& m);      ///< on rt/tf_static (latched)
  void publishRobotDescription(const std::string& urdf);  ///< on rt/robot_description (latched)
  /// Call now and then (the serve loop does, at its 50 Hz): once a reader
  /// joins rt/tf_static or rt/robot_description, sends their latched
  /// samples again 0.5, 2, 5 and 10 s later, as Fast-DDS 2.9 may not hand
  /// the held sample to a late joiner. Allocates nothing.
  void relatchForNewReaders();
  void publish(const ros::Clock& m);                ///< on rt/clock
  void publish(const ros::DiagnosticArray& m);      ///< on rt/diagnostics

  /// The newest valid command of the owning writer since the last call
  /// (robot role); false if none. Samples are validated (finite) and
  /// arbitrated in the listener, so a flood of bad or foreign samples never
  /// overwrites a good one. `age_s`, if given, is how long ago (steady
  /// clock) it arrived.
  bool takeCommand(ros::Twist& out, double* age_s = nullptr);
  /// The newest odometry received (operator role); false if none yet.
  bool latestOdometry(ros::Odometry& out);
  /// The newest rt/tf and rt/tf_static samples (operator role); false until both came.
  bool latestTransforms(ros::TFMessage& dynamic, ros::TFMessage& fixed);
  /// The URDF from rt/robot_description (operator role); false if none yet.
  bool robotDescription(std::string& urdf);
  /// The newest rt/diagnostics sample (operator role); false if none yet.
  bool latestDiagnostics(ros::DiagnosticArray& out);
  /// Publish raw bytes on cmd_vel (operator role): for hostile-sample tests.
  void publishRawCommand(const ros::Bytes& bytes);
  /// A SLAM's pose on rt/slam/pose (operator role), and raw bytes there.
  void publish(const ros::PoseWithCovarianceStamped& m);
  void publishRawPose(const ros::Bytes& bytes);
  /// The newest rt/slam/pose sample that decoded since the last call (robot
  /// role); false if none. Whether to trust it is the controller's call.
  bool takePose(ros::PoseWithCovarianceStamped& out);
  /// A goal (rt/goal_pose) or a plan (rt/plan) to walk, operator role.
  void publish(const ros::PoseStamped& m);
  void publish(const ros::Path& m);
  /// The newest goal or plan that decoded since the last call (robot role),
  /// into `goal` or `plan`: a plan's poses are swapped in, so the taker's
  /// storage goes back to the listener, and taking allocates nothing once
  /// both hold a plan's worth.
  PathRequest takePathRequest(ros::PoseStamped& goal, ros::Path& plan);

  BridgeCounters counters() const;
  /// Matched remote endpoints of our readers and writers (for waiting on discovery).
  int matched() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace leggo::runtime
