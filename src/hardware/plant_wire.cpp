#include "leggo/hardware/plant_wire.hpp"

namespace leggo::hardware {

static_assert(kWireJoints == plant::kNumJoints, "the wire carries every joint of the plant interface");

void toWire(const plant::PlantState& s, StateMessage& m) {
  m.time = s.time;
  for (int j = 0; j < kWireJoints; ++j) {
    m.q[j] = s.q[j];
    m.qd[j] = s.qd[j];
    m.tau[j] = s.tau[j];
  }
  const Eigen::Quaterniond& o = s.imu.orientation;
  m.imu_orientation[0] = o.w();
  m.imu_orientation[1] = o.x();
  m.imu_orientation[2] = o.y();
  m.imu_orientation[3] = o.z();
  for (int k = 0; k < 3; ++k) {
    m.imu_angular_velocity[k] = s.imu.angular_velocity[k];
    m.imu_linear_acceleration[k] = s.imu.linear_acceleration[k];
  }
  m.imu_stamp = s.imu.stamp;
  m.flags |= kStateImuValid;
}

void fromWire(const StateMessage& m, plant::PlantState& s) {
  s.time = m.time;
  for (int j = 0; j < kWireJoints; ++j) {
    s.q[j] = m.q[j];
    s.qd[j] = m.qd[j];
    s.tau[j] = m.tau[j];
  }
  if ((m.flags & kStateImuValid) == 0) return;
  s.imu.orientation = Eigen::Quaterniond(m.imu_orientation[0], m.imu_orientation[1], m.imu_orientation[2],
                                         m.imu_orientation[3]);
  for (int k = 0; k < 3; ++k) {
    s.imu.angular_velocity[k] = m.imu_angular_velocity[k];
    s.imu.linear_acceleration[k] = m.imu_linear_acceleration[k];
  }
  s.imu.stamp = m.imu_stamp;
}

void toWire(const plant::JointCommand& c, CommandMessage& m) {
  for (int j = 0; j < kWireJoints; ++j) m.tau[j] = c.tau[j];
}

void fromWire(const CommandMessage& m, plant::JointCommand& c) {
  for (int j = 0; j < kWireJoints; ++j) c.tau[j] = m.tau[j];
}

}  // namespace leggo::hardware
