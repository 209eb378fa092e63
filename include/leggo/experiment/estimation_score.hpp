#pragma once
// How well the state estimator (controller side: IMU and leg kinematics)
// knows where the body is, scored against MuJoCo's body state (ground truth,
// never given to the controller), with the legged-odometry field's metrics:
//   translation drift  |Δp_est − Δp_true| at the end of the run over the
//                      distance travelled, % (Δ from the first tick: the
//                      odometry frame starts where the robot stands);
//   vertical drift     the end's height error, m;
//   yaw drift          the end's heading error over the distance, deg/m;
//   velocity RMSE      of the world-frame body velocity, m/s, every tick;
//   heading error      the estimate's against the truth's, every tick: its
//                      RMS and largest, and the largest over the ticks
//                      where the IMU's own heading is within 1° of the
//                      truth's (where an estimator has no excuse: NaN if
//                      there were none);
// and, beside them, the IMU's own attitude output (what the controller
// reads of it): its heading's drift over the distance, which an estimator
// should beat, and its roll and pitch error's RMS, which walking grows.
// Beside those, the gyro's floor: the heading an estimator would have that
// took the gyro's bias as the first stand showed it (the mean of the gyro's
// error over the rows before the first command, MuJoCo's rate taken off, so
// that the body's sway does not count) and from the first command on
// integrated the gyro about the true vertical with nothing else to correct
// it; and the sideways error that heading leaves in an odometry otherwise
// exact (the true horizontal speed times the sine of that error,
// integrated). No estimator without an absolute heading does better on
// average; NaN for a run that never stood before it moved.
// The distance travelled is the truth's horizontal path, sampled every
// 0.1 s so that the body's bobbing within a step does not count. A run that
// travelled less than a metre has no per-metre figures (they are NaN).
// Not real-time code.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <limits>

#include "leggo/experiment/run_log.hpp"

namespace leggo::experiment {

struct EstimationScore {
  double distance = 0.0;                   ///< m, horizontal path of the true body
  double translation_drift_percent = 0.0;  ///< of the distance
  double vertical_drift = 0.0;             ///< m, signed (estimate − truth)
  double yaw_drift_deg_per_m = 0.0;        ///< |heading error| over the distance
  double velocity_rmse = 0.0;              ///< m/s, 3-D
  double lateral_velocity_rmse = 0.0;      ///< m/s, of the body-frame sideways velocity
  double imu_yaw_drift_deg_per_m = 0.0;    ///< |the IMU's heading error| at the end over the distance
  double imu_tilt_rms_deg = 0.0;           ///< RMS of the IMU's roll and pitch error (the angle between its up and the truth's)
  double heading_error_rms_deg = 0.0;      ///< of the estimate's heading, every tick
  double heading_error_max_deg = 0.0;      ///< likewise, the largest
  double heading_error_max_imu_within_1deg = 0.0;  ///< deg, the largest where the IMU's heading is within 1°
  double imu_heading_error_max_deg = 0.0;  ///< the IMU's own, the largest
  double gyro_floor_heading_error_max_deg = 0.0;  ///< the gyro's floor (above), its largest heading error
  double gyro_floor_lateral_drift_max_m = 0.0;    ///< m, the sideways error it leaves, the largest
};

class EstimationScorer {
 public:
  void add(const RunRow& row);
  EstimationScore finish() const;

 private:
  bool started_ = false;
  Eigen::Vector3d true0_, est0_, last_sample_;
  double last_sample_t_ = 0.0, distance_ = 0.0;
  double sq_velocity_ = 0.0, sq_lateral_ = 0.0, sq_tilt_ = 0.0, sq_heading_ = 0.0;
  double max_heading_ = 0.0, max_imu_heading_ = 0.0;
  double max_heading_imu_good_ = std::numeric_limits<double>::quiet_NaN();  // NaN until the IMU was within 1°
  long n_ = 0;
  // The gyro's floor: its error's sum over the first stand, then the
  // heading and sideways error integrated from the first command on.
  void addGyroFloor(const RunRow& row);
  Eigen::Vector3d stand_gyro_error_sum_ = Eigen::Vector3d::Zero(), stand_bias_ = Eigen::Vector3d::Zero();
  long stand_n_ = 0;
  bool walking_ = false;
  double last_t_ = 0.0, floor_heading_ = 0.0, floor_lateral_ = 0.0;
  double max_floor_heading_ = 0.0, max_floor_lateral_ = 0.0;
  Eigen::Vector3d true_end_, est_end_;
  Eigen::Quaterniond true_end_orientation_, est_end_orientation_, imu_end_orientation_;
};

}  // namespace leggo::experiment
