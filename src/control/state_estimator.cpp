#include "leggo/control/state_estimator.hpp"

#include <Eigen/LU>

#include "leggo/model/leg_kinematics.hpp"

namespace leggo::control {

namespace {

constexpr int kN = StateEstimatorModel::kStates;
constexpr Eigen::Index kP = 0;  // position block
constexpr Eigen::Index kV = 3;  // velocity block
constexpr Eigen::Index foot(std::size_t leg) { return 6 + 3 * static_cast<Eigen::Index>(leg); }

using Rows = Eigen::Matrix<double, 3, kN>;

}  // namespace

StateEstimatorModel::StateEstimatorModel(const model::RobotModel& robot, const StateEstimatorParams& params, double dt)
    : robot_(robot), params_(params), dt_(dt) {}

void resetEstimate(const StateEstimatorModel& model, StateEstimatorData& data, const plant::PlantState& state,
                   const MeasuredLegs& legs) {
  const Eigen::Matrix3d r = state.imu.orientation.toRotationMatrix();
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  std::array<Eigen::Vector3d, model::kNumLegs> tips;
  for (std::size_t i = 0; i < tips.size(); ++i) {
    tips[i] = r * legs[i].tip;
    mean += tips[i] / static_cast<double>(tips.size());
  }
  data.x.setZero();
  // The odometry frame's origin is the ground under the body (feet centres a foot's radius above it).
  data.x.segment<3>(kP) = Eigen::Vector3d(0.0, 0.0, model.robot().foot_radius - mean.z());
  for (std::size_t i = 0; i < tips.size(); ++i) data.x.segment<3>(foot(i)) = data.x.segment<3>(kP) + tips[i];
  // Known to the kinematics' accuracy at the start; the origin is the frame's own.
  const StateEstimatorParams& p = model.params();
  data.P.setZero();
  data.P.diagonal().segment<3>(kV).setConstant(p.foot_velocity_noise * p.foot_velocity_noise);
  data.P.diagonal().tail<3 * model::kNumLegs>().setConstant(p.foot_position_noise * p.foot_position_noise);
  data.body.valid = true;
}

namespace {

// The Kalman correction for a 3-row measurement z = H x + noise whose
// H P (3 × N) and innovation covariance S are at hand: exact, as P is
// symmetric (P Hᵀ = (H P)ᵀ).
// Returns false, changing nothing, for an innovation beyond the gate (its
// squared Mahalanobis length): a foot slipping or bouncing, not noise.
bool correct(StateEstimatorData& d, const Rows& hp, const Eigen::Matrix3d& s, const Eigen::Vector3d& innovation,
             double gate) {
  const Eigen::Matrix3d s_inv = s.inverse();
  if (innovation.dot(s_inv * innovation) > gate) return false;
  const Eigen::Matrix<double, kN, 3> gain = hp.transpose() * s_inv;
  d.x.noalias() += gain * innovation;
  d.P.noalias() -= gain * hp;
  d.P = 0.5 * (d.P + d.P.transpose()).eval();  // round-off must not break symmetry
  return true;
}

// p += v dt + ½ a dt², v += a dt; F = I with F(p, v) = dt I, so F P Fᵀ is
// done by rows, then by columns.
void predict(const StateEstimatorModel& model, StateEstimatorData& data, const Eigen::Matrix3d& r,
             const plant::ImuSample& imu) {
  const StateEstimatorParams& p = model.params();
  const double dt = model.dt();
  const Eigen::Vector3d a = r * imu.linear_acceleration - Eigen::Vector3d(0.0, 0.0, model::kGravity);
  data.x.segment<3>(kP) += dt * data.x.segment<3>(kV) + 0.5 * dt * dt * a;
  data.x.segment<3>(kV) += dt * a;
  data.P.middleRows<3>(kP) += dt * data.P.middleRows<3>(kV);
  data.P.middleCols<3>(kP) += dt * data.P.middleCols<3>(kV);
  const double q_v = p.acceleration_noise * p.acceleration_noise * dt;
  data.P.diagonal().segment<3>(kP).array() += q_v * dt * dt / 3.0;  // the integrated velocity noise
  data.P.diagonal().segment<3>(kV).array() += q_v;
  data.P.diagonal().tail<3 * model::kNumLegs>().array() += p.foot_drift * p.foot_drift * dt;
}

// A foot in the air, or still settling into the ground, is where the leg
// holds it, f = p + R r: its state and covariance are those of that sum (so
// it lands where the body thinks it is, and its first correction starts
// from there).
void holdFoot(const StateEstimatorModel& model, StateEstimatorData& data, std::size_t leg, const Eigen::Matrix3d& r,
              const Eigen::Vector3d& tip) {
  const double sigma = model.params().foot_position_noise;
  const auto k = foot(leg);
  data.x.segment<3>(k) = data.x.segment<3>(kP) + r * tip;
  data.P.middleRows<3>(k) = data.P.middleRows<3>(kP);
  data.P.middleCols<3>(k) = data.P.middleCols<3>(kP);
  data.P.block<3, 3>(k, k).diagonal().array() += sigma * sigma;
}

// The corrections a standing foot gives; false if either was refused.
bool correctWithFoot(const StateEstimatorModel& model, StateEstimatorData& data, std::size_t leg,
                     const Eigen::Matrix3d& r, const Eigen::Vector3d& omega, const model::JointVector& q,
                     const model::JointVector& qd, const Eigen::Vector3d& tip, const Eigen::Matrix3d& jacobian) {
  const StateEstimatorParams& p = model.params();
  const model::LegModel& leg_model = model.robot().legs[leg];
  const auto k = foot(leg);
  // A round foot rolls: its centre moves at ω_foot × (radius · up) with
  // the contact point still (up stands in for the unknown ground normal).
  const Eigen::Vector3d rolling = (r * (omega + model::tibiaAngularVelocity(leg_model, q, qd)))
                                      .cross(Eigen::Vector3d(0.0, 0.0, model.robot().foot_radius));
  data.x.segment<3>(k) += model.dt() * rolling;
  // Position: f_i − p = R r_i.
  Rows hp = data.P.middleRows<3>(k) - data.P.middleRows<3>(kP);
  Eigen::Matrix3d s = hp.middleCols<3>(k) - hp.middleCols<3>(kP);
  s.diagonal().array() += p.foot_position_noise * p.foot_position_noise;
  if (!correct(data, hp, s, r * tip - (data.x.segment<3>(k) - data.x.segment<3>(kP)), p.innovation_gate)) {
    // The foot is no longer where it stood (it slipped): it anchors again from where it is.
    data.stance_time[leg] = 0.0;
    return false;
  }
  // Velocity: a foot still but for its rolling, v = v_roll − R (ω × r_i + J q̇).
  const Eigen::Vector3d v_meas = rolling - r * (omega.cross(tip) + jacobian * qd);
  hp = data.P.middleRows<3>(kV);
  s = hp.middleCols<3>(kV);
  s.diagonal().array() += p.foot_velocity_noise * p.foot_velocity_noise;
  return correct(data, hp, s, v_meas - data.x.segment<3>(kV), p.innovation_gate);
}

// Whether the body cannot be turning: every foot settled on the ground and
// every joint still.
bool standingStill(const StateEstimatorModel& model, const StateEstimatorData& data,
                   const LegContacts& contacts) {
  for (std::size_t i = 0; i < contacts.size(); ++i)
    if (!(contacts[i].probability > 0.5) || data.stance_time[i] <= model.params().settle_time) return false;
  return data.mean_qd.cwiseAbs().maxCoeff() < model.params().still_joint_speed;
}

// The IMU's attitude with its heading's bias integral taken off; measures
// the bias on each new IMU sample while the robot stands still.
Eigen::Quaterniond correctedAttitude(const StateEstimatorModel& model, StateEstimatorData& data,
                                     const plant::PlantState& state, const LegContacts& contacts) {
  const plant::ImuSample& imu = state.imu;
  // Encoder velocities jump by a count per tick: only their average tells
  // still from slow; and still for a while, as a moving leg's averaged speed
  // also passes zero, briefly, when it turns back.
  data.mean_qd += (model.dt() / model.params().still_averaging) * (state.qd - data.mean_qd);
  data.still_time = standingStill(model, data, contacts) ? data.still_time + model.dt() : 0.0;
  if (imu.stamp != data.last_imu_stamp) {
    data.last_imu_stamp = imu.stamp;
    if (data.still_time >= 2.0 * model.params().still_averaging) {
      ++data.still_samples;
      data.gyro_bias += (imu.angular_velocity - data.gyro_bias) / static_cast<double>(data.still_samples);
    }
  }
  data.heading_correction -= (imu.orientation * data.gyro_bias).z() * model.dt();
  return (Eigen::Quaterniond(Eigen::AngleAxisd(data.heading_correction, Eigen::Vector3d::UnitZ())) * imu.orientation)
      .normalized();
}

}  // namespace

void estimateState(const StateEstimatorModel& model, StateEstimatorData& data, const plant::PlantState& state,
                   const MeasuredLegs& legs, const LegContacts& contacts) {
  if (!data.body.valid) resetEstimate(model, data, state, legs);
  const Eigen::Quaterniond orientation = correctedAttitude(model, data, state, contacts);
  const Eigen::Matrix3d r = orientation.toRotationMatrix();
  const Eigen::Vector3d omega = state.imu.angular_velocity - data.gyro_bias;
  predict(model, data, r, state.imu);
  int used = 0, down = 0;
  double depth = 0.0;
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    const auto j = static_cast<Eigen::Index>(3 * i);
    const model::JointVector q = state.q.segment<3>(j);
    const Eigen::Vector3d& tip = legs[i].tip;
    const bool in_contact = contacts[i].probability > 0.5;
    if (in_contact) {
      depth += (r * tip).z();
      ++down;
    }
    data.stance_time[i] = in_contact ? data.stance_time[i] + model.dt() : 0.0;
    if (data.stance_time[i] <= model.params().settle_time) {
      holdFoot(model, data, i, r, tip);
    } else if (correctWithFoot(model, data, i, r, omega, q, state.qd.segment<3>(j), tip, legs[i].jacobian)) {
      ++used;
    }
  }
  data.body.position = data.x.segment<3>(kP);
  data.body.velocity = data.x.segment<3>(kV);
  data.body.orientation = orientation;
  data.body.angular_velocity = omega;
  data.body.stance_legs = used;
  data.body.contact_legs = down;
  data.body.height = down > 0 ? model.robot().foot_radius - depth / down : 0.0;
}

}  // namespace leggo::control
