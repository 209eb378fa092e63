#include "leggo/experiment/estimation_score.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "leggo/model/heading.hpp"
#include "leggo/model/math.hpp"

namespace leggo::experiment {

void EstimationScorer::add(const RunRow& row) {
  if (!started_) {
    started_ = true;
    true0_ = row.body_position;
    est0_ = row.est_position;
    last_sample_ = row.body_position;
    last_sample_t_ = row.t;
  }
  if (row.t - last_sample_t_ >= 0.1 - 1e-9) {
    distance_ += (row.body_position - last_sample_).head<2>().norm();
    last_sample_ = row.body_position;
    last_sample_t_ = row.t;
  }
  const Eigen::Vector3d error = row.est_velocity - row.body_velocity;
  sq_velocity_ += error.squaredNorm();
  const Eigen::Vector3d side = row.body_orientation * Eigen::Vector3d::UnitY();
  sq_lateral_ += std::pow(error.dot(side), 2);
  // The IMU's tilt error: the angle between the body's up as it says and as it is.
  const Eigen::Vector3d up_imu = row.imu_orientation.conjugate() * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d up_true = row.body_orientation.conjugate() * Eigen::Vector3d::UnitZ();
  sq_tilt_ += std::pow(std::atan2(up_imu.cross(up_true).norm(), up_imu.dot(up_true)), 2);
  // Heading errors, in degrees (the odometry frame's heading is the world's at the start, but for noise).
  const double true_heading = model::headingOf(row.body_orientation);
  const double heading = model::degrees(std::abs(model::wrapAngle(model::headingOf(row.est_orientation) - true_heading)));
  const double imu = model::degrees(std::abs(model::wrapAngle(model::headingOf(row.imu_orientation) - true_heading)));
  sq_heading_ += heading * heading;
  max_heading_ = std::max(max_heading_, heading);
  max_imu_heading_ = std::max(max_imu_heading_, imu);
  if (imu <= 1.0) max_heading_imu_good_ = std::fmax(max_heading_imu_good_, heading);  // fmax passes NaN over
  addGyroFloor(row);
  ++n_;
  true_end_ = row.body_position;
  est_end_ = row.est_position;
  true_end_orientation_ = row.body_orientation;
  est_end_orientation_ = row.est_orientation;
  imu_end_orientation_ = row.imu_orientation;
}

void EstimationScorer::addGyroFloor(const RunRow& row) {
  const Eigen::Vector3d gyro_error = row.imu_gyro - row.body_rate;  // both in the body frame
  if (!walking_ && row.command.isZero()) {
    stand_gyro_error_sum_ += gyro_error;
    ++stand_n_;
  } else if (!walking_) {
    walking_ = true;
    if (stand_n_ > 0) stand_bias_ = stand_gyro_error_sum_ / static_cast<double>(stand_n_);
  } else {
    // The rate error about the true vertical, the stand's bias taken off.
    const double dt = row.t - last_t_;
    floor_heading_ += (row.body_orientation * (gyro_error - stand_bias_)).z() * dt;
    floor_lateral_ += row.body_velocity.head<2>().norm() * std::sin(floor_heading_) * dt;
    max_floor_heading_ = std::max(max_floor_heading_, std::abs(floor_heading_));
    max_floor_lateral_ = std::max(max_floor_lateral_, std::abs(floor_lateral_));
  }
  last_t_ = row.t;
}

EstimationScore EstimationScorer::finish() const {
  EstimationScore s;
  if (n_ == 0) return s;
  const double distance = distance_ + (true_end_ - last_sample_).head<2>().norm();  // and the last part-sample
  s.distance = distance;
  // The odometry frame's heading is the IMU's at the start (the world's,
  // but for noise); its origin is where the robot stood.
  const Eigen::Vector3d error = (est_end_ - est0_) - (true_end_ - true0_);
  const double yaw_error =
      model::wrapAngle(model::headingOf(est_end_orientation_) - model::headingOf(true_end_orientation_));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  s.translation_drift_percent = distance >= 1.0 ? 100.0 * error.norm() / distance : nan;
  s.vertical_drift = error.z();
  s.yaw_drift_deg_per_m = distance >= 1.0 ? model::degrees(std::abs(yaw_error)) / distance : nan;
  s.velocity_rmse = std::sqrt(sq_velocity_ / static_cast<double>(n_));
  s.lateral_velocity_rmse = std::sqrt(sq_lateral_ / static_cast<double>(n_));
  const double imu_yaw_error =
      model::wrapAngle(model::headingOf(imu_end_orientation_) - model::headingOf(true_end_orientation_));
  s.imu_yaw_drift_deg_per_m = distance >= 1.0 ? model::degrees(std::abs(imu_yaw_error)) / distance : nan;
  s.imu_tilt_rms_deg = model::degrees(std::sqrt(sq_tilt_ / static_cast<double>(n_)));
  s.heading_error_rms_deg = std::sqrt(sq_heading_ / static_cast<double>(n_));
  s.heading_error_max_deg = max_heading_;
  s.heading_error_max_imu_within_1deg = max_heading_imu_good_;
  s.imu_heading_error_max_deg = max_imu_heading_;
  const bool stood_first = stand_n_ > 0;
  s.gyro_floor_heading_error_max_deg = stood_first ? model::degrees(max_floor_heading_) : nan;
  s.gyro_floor_lateral_drift_max_m = stood_first ? max_floor_lateral_ : nan;
  return s;
}

}  // namespace leggo::experiment
