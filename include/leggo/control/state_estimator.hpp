#pragma once
// Body state estimation from the IMU and the kinematics of the feet in
// contact: a linear Kalman filter on the IMU's attitude (the form of MIT
// Cheetah's and legged_control's estimators, for six legs), run every
// control tick.
//
//   state      x = (p, v, f₁ … f₆, ψ, b): body origin position and
//              velocity and the six feet, world frame, the heading taken
//              off the IMU's and what is left of the vertical gyro bias
//              (26 numbers);
//   predict    p += v dt + ½ a dt², v += a dt, a = R f_imu + g, with R the
//              IMU's attitude and f_imu its specific force (the newest
//              100 Hz sample, held between samples); a standing foot
//              random-walks (slip), a foot in the air is where the leg
//              holds it (f = p + R r, its covariance that sum's);
//              ψ̇ = −b, both random-walk;
//   correct    for every foot in contact (the contact detector's
//              probability above one half) for longer than the settling
//              time of a touchdown: its kinematic position
//              f_i − p = R r_i(q), and its being still but for rolling,
//              v = ω_foot × (ρ up) − R(ω × r_i + J_i(q) q̇_i), ρ the foot's
//              radius (its centre moves as a round foot rolls); each
//              correction gated on its innovation (a slip or bounce is
//              refused, not averaged in; a foot whose position is refused
//              has slipped and anchors again where it now is).
// Before any correction the settled feet vote (foot_consensus.hpp): a
// foot whose body-velocity reading the others' median outvotes is refused
// and anchors again; each foot's noise variances are divided by its contact
// probability. Whose heading: unless `feet_correct_heading`, the feet's
// corrections leave ψ and b out (their Jacobians are zero), so the heading
// is the gyro's with the still mean's bias taken off — measured, the feet's
// read of it turned the estimate faster than the gyro's bias wanders, and
// kept as consider states they still carried that read into the position
// sideways (docs/design/state-estimation.md).
// The measurement noise is block-diagonal per leg, so the legs' 3-row
// corrections are applied one after another (exactly the joint update) and
// only 3 × 3 matrices are ever inverted. Roll and pitch are the IMU's. Its
// heading (no magnetometer is assumed) is the integral of a biased gyro, so
// the gyro bias is measured whenever the robot stands still (every foot
// down, every joint still for twice the speeds' averaging time: the body
// cannot turn) as the mean gyro reading, and its integral is taken off the
// IMU's heading; the bias is also taken off the angular velocity. What is
// left of its vertical part, b, the filter keeps estimating while walking:
// with a heading error δψ a standing foot's kinematic position and velocity
// come out turned by −δψ about the vertical, and a bias error adds b ẑ × r
// to the foot's velocity, so the stance feet measure both (heading relative
// to the feet; the bias, as feet come and go, absolutely). Heading, as for
// every legged odometry without an absolute reference, still random-walks.
//
// Core layer: no MuJoCo, no I/O. Model and Data: the parameters and the
// robot are the model, the filter's state the data. estimateState() allocates,
// throws and logs nothing.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

#include "leggo/control/contact_detector.hpp"
#include "leggo/control/measured_legs.hpp"
#include "leggo/control/stillness.hpp"
#include "leggo/model/robot_model.hpp"
#include "leggo/plant/plant_state.hpp"

namespace leggo::control {

/// Which filter estimates the body: this file's linear KF, or the invariant EKF of invariant_ekf.hpp.
enum class EstimatorFilter { LinearKf, InvariantEkf };

/// The invariant EKF's own parameters (state_estimator.invariant_ekf).
struct InvariantEkfParams {
  double accel_noise = 0.0;       ///< m/s²/√Hz, of the specific-force sample as the filter uses it (held)
  double gyro_noise = 0.0;        ///< rad/s/√Hz, of the gyro sample as the filter uses it (held)
  double still_gyro_noise = 0.0;  ///< rad/s, of one gyro sample measuring the bias while still
  double gyro_bias_prior = 0.0;   ///< rad/s, spread of each gyro bias at the start
  double gyro_bias_drift = 0.0;   ///< rad/s/√s, random walk of the gyro bias
  double accel_bias_prior = 0.0;  ///< m/s², spread of each accelerometer bias at the start
  double accel_bias_drift = 0.0;  ///< m/s²/√s, random walk of the accelerometer bias
  double tilt_prior = 0.0;        ///< rad, spread of the IMU's roll and pitch that start the filter
};

struct StateEstimatorParams {
  // From config/controller.yaml's state_estimator section (no defaults here).
  EstimatorFilter filter = EstimatorFilter::LinearKf;
  double acceleration_noise = 0.0;   ///< m/s²/√Hz, of the IMU-propagated body acceleration
  double foot_drift = 0.0;           ///< m/√s, random walk of a foot in contact (slip)
  double foot_position_noise = 0.0;  ///< m, of a foot's kinematic position
  double foot_velocity_noise = 0.0;  ///< m/s, of the body velocity one still foot gives
  double settle_time = 0.0;          ///< s after touchdown before a foot anchors the estimate
  double innovation_gate = 0.0;      ///< squared Mahalanobis length beyond which a correction is refused
  double slip_ratio = 0.0;           ///< a foot's ground force leaning further (horizontal / vertical) reads nothing
  double still_joint_speed = 0.0;    ///< rad/s: every joint slower (averaged), every foot down: the body is still
  double still_averaging = 0.0;      ///< s, time constant of the joint speeds' average for that test
  double heading_noise = 0.0;        ///< rad/√s, random walk of the IMU's heading
  double yaw_bias_prior = 0.0;       ///< rad/s, spread of the vertical gyro bias at the start
  double yaw_bias_drift = 0.0;       ///< rad/s/√s, random walk of the gyro bias
  /// Whether the stance feet may turn the heading (and the vertical gyro
  /// bias). False: the heading is the gyro's (the still mean's bias taken
  /// off), and the feet's corrections neither move it nor depend on it, so
  /// heading_noise, yaw_bias_prior and yaw_bias_drift then size nothing.
  bool feet_correct_heading = false;
  InvariantEkfParams invariant;
};

/// What the robot knows of its own body.
struct BodyEstimate {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< m, body origin, world (odometry) frame
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  ///< m/s, world frame
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  ///< body to world
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();       ///< rad/s, body frame, bias removed
  Eigen::Vector3d gyro_bias = Eigen::Vector3d::Zero();  ///< rad/s, body frame: the still mean and the filter's b
  int stance_legs = 0;  ///< feet that corrected the estimate this tick
  /// m: the body above the feet in contact, from the kinematics (their
  /// centres' mean depth along the vertical, less a foot's radius); valid
  /// for contact_legs ≥ 1.
  double height = 0.0;
  int contact_legs = 0;  ///< feet the contact detector has down
  int outvoted_legs = 0;  ///< standing feet refused this tick for reading a velocity the others do not
  bool valid = false;   ///< false until the first tick
};

class StateEstimatorModel {
 public:
  static constexpr int kStates = 6 + 3 * model::kNumLegs + 2;
  static constexpr int kHeading = 6 + 3 * model::kNumLegs;  ///< index of ψ
  static constexpr int kYawBias = kHeading + 1;             ///< index of b
  /// `robot` must outlive the model; `dt` is the control period, s.
  StateEstimatorModel(const model::RobotModel& robot, const StateEstimatorParams& params, double dt);
  const model::RobotModel& robot() const { return robot_; }
  const StateEstimatorParams& params() const { return params_; }
  double dt() const { return dt_; }

 private:
  const model::RobotModel& robot_;
  StateEstimatorParams params_;
  double dt_;
};

struct StateEstimatorData {
  using State = Eigen::Matrix<double, StateEstimatorModel::kStates, 1>;
  using Covariance = Eigen::Matrix<double, StateEstimatorModel::kStates, StateEstimatorModel::kStates>;
  State x = State::Zero();
  Covariance P = Covariance::Zero();
  std::array<double, model::kNumLegs> stance_time{};  ///< s each foot has been in contact
  Stillness stillness;
  Eigen::Vector3d gyro_bias = Eigen::Vector3d::Zero();  ///< rad/s, mean gyro reading while still
  long still_samples = 0;       ///< IMU samples in that mean
  double last_imu_stamp = -1.0;  ///< s, of the newest IMU sample used
  double heading_correction = 0.0;  ///< rad, the IMU heading's integrated still-mean bias, taken off (and ψ)
  double bias_integrated = 0.0;  ///< s the IMU's heading has integrated its bias since the filter started
  /// Still in the stand the filter started in: its mean is the bias the
  /// heading has integrated from the start, and improves all of that integral.
  bool first_stand = true;
  BodyEstimate body;
};

/// Starts the filter where the robot stands: the body origin above the
/// origin of the odometry frame at the height its feet give (their centres'
/// mean below it along the IMU's vertical, plus a foot's radius: the frame's
/// origin is on the ground), the feet where the kinematics put them. estimateState() calls it on its first tick.
void resetEstimate(const StateEstimatorModel& model, StateEstimatorData& data, const plant::PlantState& state,
                   const MeasuredLegs& legs);

/// One tick: the measured state, the legs' kinematics at it and the contact
/// detector's verdicts.
void estimateState(const StateEstimatorModel& model, StateEstimatorData& data, const plant::PlantState& state,
                   const MeasuredLegs& legs, const LegContacts& contacts);

}  // namespace leggo::control
