// The estimation scorer on a hand-made run with known errors: a body walking
// 10 m along x at 1 m/s, an estimate that starts elsewhere (the odometry
// frame's own origin), overestimates speed by 1 % and turns 1° by the end.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "leggo/experiment/estimation_score.hpp"

namespace leggo::experiment {
namespace {

TEST(EstimationScorer, ScoresDriftPerMetreAndVelocityError) {
  EstimationScorer scorer;
  RunRow row;
  const Eigen::Vector3d odom_origin(-3.0, 2.0, 0.4);
  for (int k = 0; k <= 1000; ++k) {
    const double t = 0.01 * k;
    row.t = t;
    row.body_position = Eigen::Vector3d(5.0 + t, 1.0, 0.39);
    row.body_velocity = Eigen::Vector3d(1.0, 0.0, 0.0);
    row.body_orientation = Eigen::Quaterniond::Identity();
    row.est_position = odom_origin + Eigen::Vector3d(1.01 * t, 0.0, -0.002 * t);
    row.est_velocity = Eigen::Vector3d(1.01, 0.0, 0.0);
    row.est_orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.1 * t * std::numbers::pi / 180.0, Eigen::Vector3d::UnitZ()));
    scorer.add(row);
  }
  const EstimationScore s = scorer.finish();
  EXPECT_NEAR(s.distance, 10.0, 1e-9);
  // Error at the end: 0.1 m along x, −0.02 m in height, over 10 m.
  EXPECT_NEAR(s.translation_drift_percent, 100.0 * std::hypot(0.1, 0.02) / 10.0, 1e-9);
  EXPECT_NEAR(s.vertical_drift, -0.02, 1e-9);
  EXPECT_NEAR(s.yaw_drift_deg_per_m, 0.1, 1e-9);
  EXPECT_NEAR(s.velocity_rmse, 0.01, 1e-9);
  EXPECT_NEAR(s.lateral_velocity_rmse, 0.0, 1e-12);
}

TEST(EstimationScorer, ScoresHeadingErrorsAndWhereTheImuWasRight) {
  // 101 ticks: the estimate's heading error grows 0 → 2° in 0.02° steps,
  // the IMU's 0 → 4.5° in 0.045° steps (within 1° up to tick 22, where the
  // estimate's is 0.44°). RMS of 0.02 k over k = 0..100: 0.02 √(Σk² / 101).
  EstimationScorer scorer;
  RunRow row;
  const auto yaw = [](double deg) {
    return Eigen::Quaterniond(Eigen::AngleAxisd(deg * std::numbers::pi / 180.0, Eigen::Vector3d::UnitZ()));
  };
  double sum_sq = 0.0;
  for (int k = 0; k <= 100; ++k) {
    row.t = 0.01 * k;
    row.body_orientation = yaw(30.0);
    row.est_orientation = yaw(30.0 - 0.02 * k);
    row.imu_orientation = yaw(30.0 + 0.045 * k);
    sum_sq += std::pow(0.02 * k, 2);
    scorer.add(row);
  }
  const EstimationScore s = scorer.finish();
  EXPECT_NEAR(s.heading_error_max_deg, 2.0, 1e-9);
  EXPECT_NEAR(s.heading_error_rms_deg, std::sqrt(sum_sq / 101.0), 1e-9);
  EXPECT_NEAR(s.imu_heading_error_max_deg, 4.5, 1e-9);
  EXPECT_NEAR(s.heading_error_max_imu_within_1deg, 0.44, 1e-9);
}

TEST(EstimationScorer, NoPerMetreFiguresUnderAMetre) {
  EstimationScorer scorer;
  RunRow row;
  for (int k = 0; k < 100; ++k) {
    row.t = 0.01 * k;
    scorer.add(row);
  }
  const EstimationScore s = scorer.finish();
  EXPECT_TRUE(std::isnan(s.translation_drift_percent));
  EXPECT_TRUE(std::isnan(s.yaw_drift_deg_per_m));
  EXPECT_NEAR(s.heading_error_max_imu_within_1deg, 0.0, 1e-12);  // the IMU right all along, the estimate too
}

}  // namespace
}  // namespace leggo::experiment
