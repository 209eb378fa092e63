// Metrics from a synthetic log whose answers are known in closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "leggo/sim/metrics.hpp"

namespace leggo::sim {
namespace {

TEST(Metrics, SyntheticLogGivesTheKnownAnswers) {
  constexpr double dt = 1.0 / 800, f = 1.0, amplitude = 0.01, lateral = 0.03;
  const std::array<double, 3> torque_amplitude = {10.0, 40.0, 15.0};
  MetricsAccumulator acc(f);
  RunRow row;
  row.body_orientation = Eigen::Quaterniond::Identity();
  for (int k = 0; k <= 8000; ++k) {
    const double t = k * dt;
    const bool walking = t >= 1.0;
    row.t = t;
    row.command = walking ? trajectory::Twist{0.5, 0.0, 0.0} : trajectory::Twist{};
    const double x = walking ? 0.5 * (t - 1.0) : 0.0;
    row.body_position = Eigen::Vector3d(x, 0.0, 0.39 + amplitude * std::sin(2 * std::numbers::pi * f * t));
    row.body_velocity = Eigen::Vector3d(walking ? 0.5 : 0.0, lateral, 0.0);
    for (std::size_t i = 0; i < 6; ++i) {
      row.tip[i] = Eigen::Vector3d(0.1 * static_cast<double>(i), 0.5, -0.36);
      row.tip_cmd[i] = row.tip[i] + Eigen::Vector3d(0.003, 0.004, 0.0);  // 5 mm off
    }
    for (int j = 0; j < 18; ++j) row.tau[j] = torque_amplitude[static_cast<std::size_t>(j % 3)] * std::sin(2 * std::numbers::pi * t);
    acc.add(row);
  }
  const Metrics m = acc.finish();
  EXPECT_NEAR(m.distance_m, 4.5, 1e-9);
  EXPECT_NEAR(m.commanded_speed_mps, 0.5, 1e-12);
  EXPECT_NEAR(m.mean_speed_mps, 0.5, 1e-9);
  EXPECT_NEAR(m.lateral_velocity_rms_mps, lateral, 1e-12);
  EXPECT_NEAR(m.tip_tracking_rms_m, 0.005, 1e-12);
  EXPECT_NEAR(m.body_height_p2p_m, 2 * amplitude, 1e-5);
  EXPECT_GE(m.gait_cycles, 7);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_NEAR(m.joint_torque_peak_nm[k], torque_amplitude[k], 1e-3 * torque_amplitude[k]);
    EXPECT_NEAR(m.joint_torque_rms_nm[k], torque_amplitude[k] / std::sqrt(2.0), 2e-3 * torque_amplitude[k]);
  }
}

TEST(Metrics, StandingStillWalksNothing) {
  MetricsAccumulator acc(1.0);
  RunRow row;
  row.body_orientation = Eigen::Quaterniond::Identity();
  row.body_position = Eigen::Vector3d(0, 0, 0.39);
  row.body_velocity.setZero();
  for (int k = 0; k < 1000; ++k) {
    row.t = k / 800.0;
    acc.add(row);
  }
  const Metrics m = acc.finish();
  EXPECT_EQ(m.distance_m, 0.0);
  EXPECT_EQ(m.mean_speed_mps, 0.0);
  EXPECT_EQ(m.gait_cycles, 0);
}

}  // namespace
}  // namespace leggo::sim
