#pragma once
// The robot's outputs on DDS, as ROS messages: odometry (the controller's
// state estimate on rt/odom; where the plant knows the truth, it on
// rt/ground_truth/odom), the odom → base_link transform, joint states and the
// plant's clock at 50 Hz, each new IMU sample as it arrives, the legs' health
// on rt/diagnostics (1 Hz of the monotonic clock, and at once on a change);
// once, latched: the URDF and the fixed frames (imu, the leg tips), so that
// rviz draws the robot with robot_state_publisher's help or a URDF display alone.

#include "leggo/plant/plant_state.hpp"
#include "leggo/runtime/dds_bridge.hpp"
#include "leggo/runtime/health_diagnostics.hpp"
#include "leggo/runtime/live_robot.hpp"
#include "leggo/ros/ros_messages.hpp"
#include "leggo/runtime/serve_plant.hpp"

namespace leggo::runtime {

/// What rt/diagnostics reports: the controller's leg health and the state
/// machine's state; stale sensors while the plant has been silent `silent_for` s.
HealthSnapshot healthOf(const LiveRobot& live, double time, double silent_for = -1.0);

class ServePublisher {
 public:
  /// Publishes the latched URDF and fixed frames.
  ServePublisher(DdsBridge& bridge, const model::RobotModel& robot);

  /// Stamps are the plant's time (the simulator's, or the driver's clock
  /// since it started); `truth` may be null; `wall_now` s on the monotonic clock.
  void publishState(const LiveRobot& live, const plant::PlantState& sensed, const PlantTruth* truth, double wall_now);
  /// rt/diagnostics when due; stamped with the plant's last time. While the
  /// plant is silent its time stands still, so the schedule follows the
  /// monotonic clock (`wall_now`), not it.
  void publishHealthIfDue(const LiveRobot& live, double plant_time, double wall_now, double silent_for = -1.0);
  void publishImuIfNew(const plant::PlantState& sensed);

 private:
  DdsBridge& bridge_;
  ros::JointState joints_;
  ros::TFMessage odom_tf_;  // odom → base_link
  ros::TFMessage map_tf_;   // that, and map → odom once the controller has a map pose
  double last_imu_ = -1.0;
  DiagnosticsSchedule schedule_{1.0};
};

}  // namespace leggo::runtime
