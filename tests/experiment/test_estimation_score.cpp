// The estimation scorer on a hand-made run with known errors: a body walking
// 10 m along x at 1 m/s, an estimate that starts elsewhere (the odometry
// frame's own origin), overestimates speed by 1 % and turns 1° by the end.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "leggo/experiment/estimation_score.hpp"
#include "leggo/model/math.hpp"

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

// The gyro's floor on a hand-made run: 2 s standing while the body sways
// (MuJoCo's rate nonzero, the gyro reading it plus a bias b0 and an
// alternating error that averages out), then 10 s walking at 1 m/s with the
// bias stepped by c about the body's y axis, the body rolled 30°: the true
// vertical sees c·sin 30°, so the floor's heading error is c/2·τ after τ s
// and its sideways error ∫ sin(c/2·τ) dτ = (1 − cos(c/2·T)) / (c/2).
TEST(EstimationScorer, GyroFloorIntegratesTheBiasTheStandDidNotSee) {
  EstimationScorer scorer;
  RunRow row;
  const Eigen::Vector3d b0(3e-4, -2e-4, 7e-4);
  const double c = 2e-3, dt = 0.01;
  const Eigen::Quaterniond rolled(Eigen::AngleAxisd(std::numbers::pi / 6.0, Eigen::Vector3d::UnitX()));
  for (int k = 0; k <= 1200; ++k) {
    row.t = dt * k;
    const bool walking = k > 200;
    row.command = walking ? trajectory::Twist{1.0, 0.0, 0.0} : trajectory::Twist{};
    row.body_orientation = rolled;
    row.body_velocity = walking ? Eigen::Vector3d(1.0, 0.0, 0.0) : Eigen::Vector3d::Zero();
    row.body_rate = walking ? Eigen::Vector3d::Zero() : Eigen::Vector3d(0.05 * std::sin(row.t), 0.0, 0.02);
    const double alternating = (k % 2 == 0 ? 1.0 : -1.0) * 1e-3;
    row.imu_gyro = row.body_rate + b0 + (walking ? Eigen::Vector3d(0.0, c, 0.0) : Eigen::Vector3d(alternating, 0, 0));
    scorer.add(row);
  }
  const EstimationScore s = scorer.finish();
  // The stand's 201 rows hold one more +1e-3 than −1e-3: a mean of 1e-3/201 about x, which the roll keeps off z.
  const double rate = c / 2.0, walk = dt * (1200 - 201);  // integrated from the row after the first command
  EXPECT_NEAR(s.gyro_floor_heading_error_max_deg, model::degrees(rate * walk), 1e-9);
  EXPECT_NEAR(s.gyro_floor_lateral_drift_max_m, (1.0 - std::cos(rate * walk)) / rate, 2e-4);
}

TEST(EstimationScorer, NoGyroFloorForARunThatNeverStood) {
  EstimationScorer scorer;
  RunRow row;
  row.command = trajectory::Twist{0.5, 0.0, 0.0};
  for (int k = 0; k < 100; ++k) {
    row.t = 0.01 * k;
    scorer.add(row);
  }
  const EstimationScore s = scorer.finish();
  EXPECT_TRUE(std::isnan(s.gyro_floor_heading_error_max_deg));
  EXPECT_TRUE(std::isnan(s.gyro_floor_lateral_drift_max_m));
}

}  // namespace
}  // namespace leggo::experiment
