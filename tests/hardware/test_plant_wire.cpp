// The plant interface on the wire and back, and the drive-side watchdog.
// Field order on the wire is the contract with a vendor's driver: the
// quaternion is (w, x, y, z) there while Eigen stores (x, y, z, w), so the
// checks use hand-written wire values, not a round trip alone.
#include <gtest/gtest.h>

#include "leggo/hardware/drive_watchdog.hpp"
#include "leggo/hardware/plant_wire.hpp"

namespace leggo::hardware {
namespace {

TEST(PlantWire, StateFieldsLandWhereTheWireFormatSays) {
  plant::PlantState s;
  s.time = 1.25;
  for (int j = 0; j < plant::kNumJoints; ++j) {
    s.q[j] = 0.01 * j;
    s.qd[j] = -0.1 * j;
    s.tau[j] = 2.0 * j;
  }
  s.imu.orientation = Eigen::Quaterniond(0.5, 0.5, -0.5, 0.5);  // w, x, y, z
  s.imu.angular_velocity = {0.1, 0.2, 0.3};
  s.imu.linear_acceleration = {-1.0, 0.5, 9.8};
  s.imu.stamp = 1.24;
  StateMessage m;
  toWire(s, m);
  EXPECT_EQ(m.flags & kStateImuValid, kStateImuValid);
  EXPECT_DOUBLE_EQ(m.time, 1.25);
  EXPECT_DOUBLE_EQ(m.q[7], 0.07);
  EXPECT_DOUBLE_EQ(m.qd[17], -1.7);
  EXPECT_DOUBLE_EQ(m.tau[3], 6.0);
  EXPECT_DOUBLE_EQ(m.imu_orientation[0], 0.5);   // w first
  EXPECT_DOUBLE_EQ(m.imu_orientation[2], -0.5);  // y
  EXPECT_DOUBLE_EQ(m.imu_angular_velocity[2], 0.3);
  EXPECT_DOUBLE_EQ(m.imu_linear_acceleration[2], 9.8);
  EXPECT_DOUBLE_EQ(m.imu_stamp, 1.24);
  plant::PlantState back;
  fromWire(m, back);
  EXPECT_EQ(back.q, s.q);
  EXPECT_EQ(back.qd, s.qd);
  EXPECT_EQ(back.tau, s.tau);
  EXPECT_TRUE(back.imu.orientation.coeffs().isApprox(s.imu.orientation.coeffs()));
  EXPECT_EQ(back.imu.linear_acceleration, s.imu.linear_acceleration);
}

TEST(PlantWire, AStateWithoutAnImuSampleLeavesTheLastOne) {
  StateMessage m;  // flags 0
  m.imu_orientation[0] = 0.0;
  m.imu_orientation[3] = 1.0;
  plant::PlantState s;
  s.imu.angular_velocity = {1, 2, 3};
  fromWire(m, s);
  EXPECT_EQ(s.imu.angular_velocity, Eigen::Vector3d(1, 2, 3));
  EXPECT_TRUE(s.imu.orientation.coeffs().isApprox(Eigen::Quaterniond::Identity().coeffs()));
}

TEST(PlantWire, CommandTorquesInJointOrder) {
  plant::JointCommand c;
  for (int j = 0; j < plant::kNumJoints; ++j) c.tau[j] = 10.0 + j;
  CommandMessage m;
  toWire(c, m);
  EXPECT_DOUBLE_EQ(m.tau[0], 10.0);
  EXPECT_DOUBLE_EQ(m.tau[17], 27.0);
  plant::JointCommand back;
  fromWire(m, back);
  EXPECT_EQ(back.tau, c.tau);
}

TEST(DriveWatchdog, DampsUntilCommandedAndAgainAfterTheTimeout) {
  DriveWatchdog w(0.010, 5.0);
  const std::int64_t ms = 1'000'000;
  EXPECT_TRUE(w.mustDamp(0)) << "no controller yet";
  EXPECT_EQ(w.trips(), 0u) << "not a trip: commands never came";
  w.commanded(100 * ms);
  EXPECT_FALSE(w.mustDamp(105 * ms));
  EXPECT_FALSE(w.mustDamp(110 * ms)) << "exactly the timeout is still in time";
  EXPECT_TRUE(w.mustDamp(111 * ms));
  EXPECT_TRUE(w.mustDamp(120 * ms));
  EXPECT_EQ(w.trips(), 1u) << "one trip, however long the silence";
  EXPECT_NEAR(w.lastTripSilence(), 0.011, 1e-12);
  EXPECT_NEAR(w.checkBeforeLastTripSilence(), 0.010, 1e-12) << "the check before the trip: the 110 ms one";
  w.commanded(130 * ms);
  EXPECT_FALSE(w.mustDamp(131 * ms));
  const double qd[3] = {1.0, -2.0, 0.0};
  double tau[3] = {9, 9, 9};
  w.damp(qd, tau, 3);
  EXPECT_DOUBLE_EQ(tau[0], -5.0);
  EXPECT_DOUBLE_EQ(tau[1], 10.0);
  EXPECT_DOUBLE_EQ(tau[2], 0.0);
}

}  // namespace
}  // namespace leggo::hardware
