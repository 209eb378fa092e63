#include "leggo/runtime/serve_publisher.hpp"

#include <cmath>
#include <string>

#include "leggo/config/robot_urdf.hpp"

namespace leggo::runtime {
namespace {

// ROS: pose in the odom frame, twist in the child (body) frame.
ros::Odometry odometry(const ros::Time& stamp, const Eigen::Vector3d& p, const Eigen::Quaterniond& q,
                       const Eigen::Vector3d& world_velocity, const Eigen::Vector3d& body_rate) {
  ros::Odometry odom;
  odom.header.stamp = stamp;
  odom.header.frame_id = "odom";
  odom.child_frame_id = "base_link";
  odom.position = {p.x(), p.y(), p.z()};
  odom.orientation = {q.x(), q.y(), q.z(), q.w()};
  const Eigen::Vector3d v = q.inverse() * world_velocity;
  odom.twist.linear = {v.x(), v.y(), v.z()};
  odom.twist.angular = {body_rate.x(), body_rate.y(), body_rate.z()};
  return odom;
}

}  // namespace

HealthSnapshot healthOf(const LiveRobot& live, double time, double silent_for) {
  const control::Controller& c = live.controller();
  return {&c.health(), c.parkedLeg(),       live.machine().state(), live.machine().stopReason(),
          time,        live.robot().name, silent_for};
}

ServePublisher::ServePublisher(DdsBridge& bridge, const model::RobotModel& robot) : bridge_(bridge) {
  for (int i = 0; i < model::kNumLegs; ++i)
    for (int k = 0; k < 3; ++k) joints_.name.push_back(config::urdfJointName(i, k));  // as the URDF names them
  joints_.position.resize(18);
  joints_.velocity.resize(18);
  joints_.effort.resize(18);
  bridge_.publishRobotDescription(config::buildUrdf(robot));
  ros::TFMessage fixed;
  for (const config::FixedFrame& f : config::fixedFrames(robot)) {
    ros::TransformStamped t;
    t.header.frame_id = f.parent;
    t.child_frame_id = f.child;
    t.translation = {f.offset.x(), f.offset.y(), f.offset.z()};
    fixed.transforms.push_back(t);
  }
  bridge_.publishStatic(fixed);
  odom_tf_.transforms.resize(1);
  odom_tf_.transforms[0].header.frame_id = "odom";
  odom_tf_.transforms[0].child_frame_id = "base_link";
  // With a map pose: the same, and map → odom after it (REP 105).
  map_tf_.transforms.resize(2);
  map_tf_.transforms[0] = odom_tf_.transforms[0];
  map_tf_.transforms[1].header.frame_id = "map";
  map_tf_.transforms[1].child_frame_id = "odom";
}

void ServePublisher::publishState(const LiveRobot& live, const plant::PlantState& sensed, const PlantTruth* truth,
                                  double wall_now) {
  const control::BodyEstimate& e = live.estimate();
  const ros::Time stamp = ros::Time::fromSeconds(sensed.time);
  bridge_.publish(ros::Clock{stamp});  // the stamps below are simulated time
  bridge_.publish(odometry(stamp, e.position, e.orientation, e.velocity, e.angular_velocity));
  const control::MapLocalizerData& localizer = live.controller().localizer();
  ros::TFMessage& tf = localizer.localized ? map_tf_ : odom_tf_;
  ros::TransformStamped& t = tf.transforms[0];
  t.header.stamp = stamp;
  t.translation = {e.position.x(), e.position.y(), e.position.z()};
  t.rotation = {e.orientation.x(), e.orientation.y(), e.orientation.z(), e.orientation.w()};
  if (localizer.localized) {
    ros::TransformStamped& m = tf.transforms[1];
    const double half = 0.5 * localizer.transform.z();
    m.header.stamp = stamp;
    m.translation = {localizer.transform.x(), localizer.transform.y(), 0.0};
    m.rotation = {0.0, 0.0, std::sin(half), std::cos(half)};
  }
  bridge_.publish(tf);
  if (truth != nullptr)
    bridge_.publishGroundTruth(
        odometry(stamp, truth->position, truth->orientation, truth->linear_velocity, truth->angular_velocity));
  joints_.header.stamp = stamp;
  for (int j = 0; j < 18; ++j) {
    joints_.position[static_cast<std::size_t>(j)] = sensed.q[j];
    joints_.velocity[static_cast<std::size_t>(j)] = sensed.qd[j];
    joints_.effort[static_cast<std::size_t>(j)] = sensed.tau[j];
  }
  bridge_.publish(joints_);
  bridge_.relatchForNewReaders();
  publishHealthIfDue(live, sensed.time, wall_now);
}

void ServePublisher::publishHealthIfDue(const LiveRobot& live, double plant_time, double wall_now,
                                        double silent_for) {
  const HealthSnapshot snap = healthOf(live, plant_time, silent_for);
  if (!schedule_.due(wall_now, healthSignature(snap))) return;
  bridge_.publish(healthDiagnostics(snap));
}

void ServePublisher::publishImuIfNew(const plant::PlantState& sensed) {
  if (sensed.imu.stamp == last_imu_) return;
  last_imu_ = sensed.imu.stamp;
  ros::Imu imu;
  imu.header.stamp = ros::Time::fromSeconds(sensed.imu.stamp);
  imu.header.frame_id = "imu";
  const auto& q = sensed.imu.orientation;
  imu.orientation = {q.x(), q.y(), q.z(), q.w()};
  const auto& w = sensed.imu.angular_velocity;
  const auto& a = sensed.imu.linear_acceleration;
  imu.angular_velocity = {w.x(), w.y(), w.z()};
  imu.linear_acceleration = {a.x(), a.y(), a.z()};
  bridge_.publish(imu);
}

}  // namespace leggo::runtime
