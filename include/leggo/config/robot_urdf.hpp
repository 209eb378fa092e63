#pragma once
// The robot description as URDF, for ROS users' tools (robot_state_publisher,
// rviz) and for `leggo model --urdf`; the names and axes the MuJoCo model
// (sim/model_builder.hpp) shares with it. Not core: it writes text.

#include <string>
#include <vector>

#include "leggo/model/robot_model.hpp"

namespace leggo::config {

/// Each joint's axis in its parent's frame: coxa yaw, femur pitch up, tibia fold down.
inline constexpr const char* kJointAxes[3] = {"0 0 1", "0 -1 0", "0 1 0"};

/// The robot alone: links, joints, limits, inertias, a frame per foot and the IMU's.
std::string buildUrdf(const model::RobotModel& robot);

/// A fixed frame of the URDF: `child` at `offset` in `parent`, no rotation.
struct FixedFrame {
  std::string parent, child;
  Eigen::Vector3d offset;
};
/// The URDF's fixed frames, as tf_static gives them: base_link -> imu (at
/// the body's centre of mass), then each tibia -> its tip.
std::vector<FixedFrame> fixedFrames(const model::RobotModel& robot);

/// "FL_coxa" etc.: the MJCF's joints and bodies, the URDF's links.
std::string jointName(int leg, int joint);
/// The URDF's joint names, apart from its links' ("FL_coxa_joint"): what
/// `joint_states` names, as ROS tools match the two.
std::string urdfJointName(int leg, int joint);

}  // namespace leggo::config
