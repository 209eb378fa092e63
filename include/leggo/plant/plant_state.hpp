#pragma once
// The plant interface: what a robot (the simulator or a hardware driver)
// gives the controller every tick, and what it takes back. Plain data.
//
// Joint order everywhere: leg-major in LegId order (FL, ML, RL, FR, MR, RR),
// coxa, femur, tibia within a leg: index = 3 × leg + joint.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace leggo::plant {

inline constexpr int kNumJoints = 18;
using JointVector = Eigen::Matrix<double, kNumJoints, 1>;

constexpr int jointIndex(int leg, int joint) { return 3 * leg + joint; }

/// The latest IMU sample (the IMU runs at 100 Hz, slower than control).
struct ImuSample {
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  ///< body to world
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();        ///< rad/s, body frame
  Eigen::Vector3d linear_acceleration = Eigen::Vector3d::Zero();     ///< m/s², specific force, body frame
  double stamp = 0.0;  ///< s, when it was taken
};

struct PlantState {
  double time = 0.0;                          ///< s since the start of the run
  JointVector q = JointVector::Zero();        ///< rad, joint encoders
  JointVector qd = JointVector::Zero();       ///< rad/s
  JointVector tau = JointVector::Zero();      ///< N·m, measured (SEA spring) torque
  ImuSample imu;
};

struct JointCommand {
  JointVector tau = JointVector::Zero();  ///< N·m, torque to apply, within the peak ratings
};

}  // namespace leggo::plant
