#include "leggo/experiment/mcap_log.hpp"

#include <cmath>
#include <string>

#include "leggo/config/robot_urdf.hpp"

namespace leggo::experiment {
namespace {

ros::Vector3 vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
ros::Quaternion quat(const Eigen::Quaterniond& q) { return {q.x(), q.y(), q.z(), q.w()}; }

ros::Odometry odometry(const ros::Time& stamp, const Eigen::Vector3d& p, const Eigen::Quaterniond& q,
                       const Eigen::Vector3d& v) {
  ros::Odometry o;
  o.header = {stamp, "odom"};
  o.child_frame_id = "base_link";
  o.position = vec(p);
  o.orientation = quat(q);
  o.twist.linear = vec(v);  // world frame, as the log's
  return o;
}

}  // namespace

McapLog::McapLog(const std::filesystem::path& path, const model::RobotModel& robot)
    : mcap_(path, "ros2", "leggo 0.1.0") {
  std::map<std::string, std::uint16_t> schemas;
  auto channel = [&](const std::string& type, const std::string& topic) {
    if (!schemas.count(type)) schemas[type] = mcap_.addSchema(type, "ros2msg", ros::messageDefinition(type));
    return mcap_.addChannel(schemas[type], topic, "cdr");
  };
  tf_ = channel("tf2_msgs/msg/TFMessage", "/tf");
  tf_static_ = channel("tf2_msgs/msg/TFMessage", "/tf_static");
  joints_ = channel("sensor_msgs/msg/JointState", "/joint_states");
  imu_ = channel("sensor_msgs/msg/Imu", "/imu");
  odom_ = channel("nav_msgs/msg/Odometry", "/odom");
  truth_ = channel("nav_msgs/msg/Odometry", "/ground_truth/odom");
  cmd_ = channel("geometry_msgs/msg/Twist", "/cmd_vel");
  contacts_ = channel("leggo_msgs/msg/FootContacts", "/foot_contacts");
  diagnostics_ = channel("diagnostic_msgs/msg/DiagnosticArray", "/diagnostics");
  for (int i = 0; i < model::kNumLegs; ++i)
    for (int k = 0; k < 3; ++k) joint_state_.name.push_back(config::urdfJointName(i, k));  // the URDF's names
  // The fixed frames, as leggo serve publishes them.
  for (const config::FixedFrame& f : config::fixedFrames(robot)) {
    ros::TransformStamped t;
    t.header.frame_id = f.parent;
    t.child_frame_id = f.child;
    t.translation = vec(f.offset);
    fixed_frames_.transforms.push_back(t);
  }
}

void McapLog::put(std::uint16_t channel, double t) {
  const auto ns = static_cast<std::uint64_t>(std::llround(t * 1e9));
  mcap_.write(channel, ns, ns, bytes_.data(), bytes_.size());
}

void McapLog::write(const RunRow& r, const control::LegHealthData& health) {
  if (ticks_++ % kEvery != 0) return;
  const ros::Time stamp = ros::Time::fromSeconds(r.t);
  if (ticks_ == 1) {
    for (auto& t : fixed_frames_.transforms) t.header.stamp = stamp;
    ros::encode(fixed_frames_, bytes_);
    put(tf_static_, r.t);
  }
  ros::TFMessage tf;
  tf.transforms.resize(1);
  tf.transforms[0].header = {stamp, "odom"};
  tf.transforms[0].child_frame_id = "base_link";
  tf.transforms[0].translation = vec(r.est_position);
  tf.transforms[0].rotation = quat(r.est_orientation);
  ros::encode(tf, bytes_);
  put(tf_, r.t);

  joint_state_.header.stamp = stamp;
  joint_state_.position.assign(r.q.data(), r.q.data() + r.q.size());
  joint_state_.velocity.assign(r.qd.data(), r.qd.data() + r.qd.size());
  joint_state_.effort.assign(r.tau.data(), r.tau.data() + r.tau.size());  // the SEA springs' torque, measured
  ros::encode(joint_state_, bytes_);
  put(joints_, r.t);

  ros::Imu imu;
  imu.header = {stamp, "imu"};
  imu.orientation = quat(r.imu_orientation);
  imu.angular_velocity = vec(r.imu_gyro);
  imu.linear_acceleration = vec(r.imu_accel);
  ros::encode(imu, bytes_);
  put(imu_, r.t);

  ros::encode(odometry(stamp, r.est_position, r.est_orientation, r.est_velocity), bytes_);
  put(odom_, r.t);
  ros::Odometry truth = odometry(stamp, r.body_position, r.body_orientation, r.body_velocity);
  truth.twist.angular = vec(r.body_rate);
  ros::encode(truth, bytes_);
  put(truth_, r.t);

  ros::encode(ros::Twist{{r.command.vx, r.command.vy, 0.0}, {0.0, 0.0, r.command.wz}}, bytes_);
  put(cmd_, r.t);

  ros::FootContacts feet;
  feet.header = {stamp, "base_link"};
  for (int i = 0; i < model::kNumLegs; ++i) {
    const auto k = static_cast<std::size_t>(i);
    feet.name.emplace_back(model::kLegNames[k]);
    feet.contact.push_back(r.contact_est[k] ? 1 : 0);
    feet.normal_force.push_back(r.normal_est[k]);
    feet.contact_truth.push_back(r.contact[k] ? 1 : 0);
    feet.normal_force_truth.push_back(r.normal_force[k]);
  }
  ros::encode(feet, bytes_);
  put(contacts_, r.t);

  if (r.t - last_diagnostics_ >= 1.0 - 1e-9) {  // 1 Hz, as leggo serve
    last_diagnostics_ = r.t;
    ros::DiagnosticArray d;
    d.header.stamp = stamp;
    for (int i = 0; i < model::kNumLegs; ++i) {
      const control::LegHealth& h = health.legs[static_cast<std::size_t>(i)];
      ros::DiagnosticStatus s;
      const std::string leg(model::kLegNames[static_cast<std::size_t>(i)]);
      s.name = "leggo: leg " + leg;
      s.hardware_id = leg;
      s.level = h.failed ? ros::DiagnosticStatus::kError : ros::DiagnosticStatus::kOk;
      s.message = h.failed ? "failed: " + std::string(control::toString(h.reason)) : "ok";
      d.status.push_back(s);
    }
    ros::encode(d, bytes_);
    put(diagnostics_, r.t);
  }
}

}  // namespace leggo::experiment
