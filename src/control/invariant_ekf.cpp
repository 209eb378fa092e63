#include "leggo/control/invariant_ekf.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <cmath>

#include "leggo/control/foot_consensus.hpp"
#include "leggo/model/math.hpp"

namespace leggo::control {

namespace {

using Model = InvariantEkfModel;
constexpr int kN = invariant_ekf::kStates;
constexpr Eigen::Index kR = invariant_ekf::kAttitude;
constexpr Eigen::Index kV = invariant_ekf::kVelocity;
constexpr Eigen::Index kP = invariant_ekf::kPosition;
constexpr Eigen::Index kBg = invariant_ekf::kGyroBias;
constexpr Eigen::Index kBa = invariant_ekf::kAccelBias;
constexpr Eigen::Index foot(std::size_t leg) { return invariant_ekf::kFeet + 3 * static_cast<Eigen::Index>(leg); }

using Rows = Eigen::Matrix<double, 3, kN>;
using Gain = Eigen::Matrix<double, kN, 3>;
using Vector = Eigen::Matrix<double, kN, 1>;

const Eigen::Vector3d kGravityVector(0.0, 0.0, -model::kGravity);

using model::skew;

Eigen::Matrix3d expSO3(const Eigen::Vector3d& w) {
  const double angle = w.norm();
  if (angle < 1e-12) return Eigen::Matrix3d::Identity() + skew(w);
  return Eigen::AngleAxisd(angle, w / angle).toRotationMatrix();
}

// SO(3)'s left Jacobian: how SE_K(3)'s exponential carries the translations.
Eigen::Matrix3d leftJacobian(const Eigen::Vector3d& w) {
  const double a = w.norm();
  const Eigen::Matrix3d k = skew(w);
  if (a < 1e-6) return Eigen::Matrix3d::Identity() + 0.5 * k + (k * k) / 6.0;
  return Eigen::Matrix3d::Identity() + ((1.0 - std::cos(a)) / (a * a)) * k + ((a - std::sin(a)) / (a * a * a)) * (k * k);
}

// X ← exp(δ) X, b ← b + δ_b: the correction on the group.
void applyCorrection(InvariantEkfData& d, const Vector& delta) {
  const Eigen::Vector3d phi = delta.segment<3>(kR);
  const Eigen::Matrix3d turn = expSO3(phi);
  const Eigen::Matrix3d jl = leftJacobian(phi);
  d.attitude = turn * d.attitude;
  d.velocity = turn * d.velocity + jl * delta.segment<3>(kV);
  d.position = turn * d.position + jl * delta.segment<3>(kP);
  for (std::size_t i = 0; i < d.feet.size(); ++i) d.feet[i] = turn * d.feet[i] + jl * delta.segment<3>(foot(i));
  d.gyro_bias += delta.segment<3>(kBg);
  d.accel_bias += delta.segment<3>(kBa);
}

// A 3-row measurement whose H P (3 × N) and innovation ν = H ξ + noise
// (S its covariance) are at hand: ξ̂ = K ν, and the estimate moves by −ξ̂.
// False, changing nothing, beyond the gate (a slip or a bounce, not noise).
// `heading_fixed`: the heading (the world-vertical rotation error) and the
// gyro's bias about the body's vertical are consider states (Schmidt): the
// gain's rows for them are zero, which leaves their values and their own
// 2 × 2 covariance as they were and updates the rest exactly.
bool correct(InvariantEkfData& d, const Rows& hp, const Eigen::Matrix3d& s, const Eigen::Vector3d& innovation,
             double gate, bool heading_fixed = false) {
  const Eigen::Matrix3d s_inv = s.inverse();
  if (innovation.dot(s_inv * innovation) > gate) return false;
  Gain gain = hp.transpose() * s_inv;
  constexpr Eigen::Index kYaw = kR + 2, kYawBias = kBg + 2;
  const double p_yaw = d.P(kYaw, kYaw), p_cross = d.P(kYaw, kYawBias), p_bias = d.P(kYawBias, kYawBias);
  d.P.noalias() -= gain * hp;
  if (heading_fixed) {
    gain.row(kYaw).setZero();
    gain.row(kYawBias).setZero();
    d.P(kYaw, kYaw) = p_yaw;
    d.P(kYaw, kYawBias) = d.P(kYawBias, kYaw) = p_cross;
    d.P(kYawBias, kYawBias) = p_bias;
  }
  applyCorrection(d, -(gain * innovation));
  return true;
}

// The covariance through F = I + A dt, A the right-invariant error's
// dynamics with the biases (ξ̇_R = −R ζ_g, ξ̇_v = g× ξ_R − v×R ζ_g − R ζ_a,
// ξ̇_p = ξ_v − p×R ζ_g, ξ̇_d = −d×R ζ_g), and the noise through the
// adjoint, then the mean. Each row block of F P takes rows not yet changed
// (p, then v, then R, then the feet), and so does each column of (F P) Fᵀ.
void predict(const Model& model, InvariantEkfData& d, const Eigen::Vector3d& omega, const Eigen::Vector3d& accel) {
  const StateEstimatorParams& p = model.params();
  const InvariantEkfParams& ip = p.invariant;
  const double dt = model.dt();
  const Eigen::Matrix3d r = d.attitude;
  const Eigen::Matrix3d r_dt = dt * r;
  const Eigen::Matrix3d vr_dt = skew(d.velocity) * r_dt;
  const Eigen::Matrix3d pr_dt = skew(d.position) * r_dt;
  const Eigen::Matrix3d g_dt = dt * skew(kGravityVector);
  auto& P = d.P;
  P.middleRows<3>(kP) += dt * P.middleRows<3>(kV) - pr_dt * P.middleRows<3>(kBg);
  P.middleRows<3>(kV) += g_dt * P.middleRows<3>(kR) - vr_dt * P.middleRows<3>(kBg) - r_dt * P.middleRows<3>(kBa);
  P.middleRows<3>(kR) -= r_dt * P.middleRows<3>(kBg);
  for (std::size_t i = 0; i < d.feet.size(); ++i)
    P.middleRows<3>(foot(i)) -= (skew(d.feet[i]) * r_dt) * P.middleRows<3>(kBg);
  P.middleCols<3>(kP) += dt * P.middleCols<3>(kV) - P.middleCols<3>(kBg) * pr_dt.transpose();
  P.middleCols<3>(kV) += P.middleCols<3>(kR) * g_dt.transpose() - P.middleCols<3>(kBg) * vr_dt.transpose() -
                         P.middleCols<3>(kBa) * r_dt.transpose();
  P.middleCols<3>(kR) -= P.middleCols<3>(kBg) * r_dt.transpose();
  for (std::size_t i = 0; i < d.feet.size(); ++i)
    P.middleCols<3>(foot(i)) -= P.middleCols<3>(kBg) * (skew(d.feet[i]) * r_dt).transpose();
  // The gyro's noise reaches every translation through the adjoint (Ad_X's
  // column for it is R, v×R, p×R, d×R); the accelerometer's only v.
  Gain g = Gain::Zero();
  g.middleRows<3>(kR) = r;
  g.middleRows<3>(kV) = skew(d.velocity) * r;
  g.middleRows<3>(kP) = skew(d.position) * r;
  for (std::size_t i = 0; i < d.feet.size(); ++i) g.middleRows<3>(foot(i)) = skew(d.feet[i]) * r;
  P.noalias() += (ip.gyro_noise * ip.gyro_noise * dt) * (g * g.transpose());
  P.block<3, 3>(kV, kV).diagonal().array() += ip.accel_noise * ip.accel_noise * dt;
  for (std::size_t i = 0; i < d.feet.size(); ++i)
    P.block<3, 3>(foot(i), foot(i)).diagonal().array() += p.foot_drift * p.foot_drift * dt;
  P.block<3, 3>(kBg, kBg).diagonal().array() += ip.gyro_bias_drift * ip.gyro_bias_drift * dt;
  P.block<3, 3>(kBa, kBa).diagonal().array() += ip.accel_bias_drift * ip.accel_bias_drift * dt;
  // The mean.
  const Eigen::Vector3d a = r * accel + kGravityVector;
  d.position += dt * d.velocity + 0.5 * dt * dt * a;
  d.velocity += dt * a;
  d.attitude = r * expSO3(omega * dt);
}

// A foot in the air, or settling, is where the leg holds it, d = p + R r:
// its error is then ξ_p and the kinematics' own (an isotropic noise stays
// isotropic turned to the world).
void holdFoot(const Model& model, InvariantEkfData& d, std::size_t leg, const Eigen::Vector3d& tip) {
  const double sigma = model.params().foot_position_noise;
  const auto k = foot(leg);
  d.feet[leg] = d.position + d.attitude * tip;
  d.P.middleRows<3>(k) = d.P.middleRows<3>(kP);
  d.P.middleCols<3>(k) = d.P.middleCols<3>(kP);
  d.P.block<3, 3>(k, k).diagonal().array() += sigma * sigma;
}

// A standing foot's kinematics, r = Rᵀ (d − p): the innovation
// ν = d − p − R r = ξ_d − ξ_p (H constant, as the filter's invariance
// gives); its noise divided by the contact probability (`vote.weight`).
bool correctWithFoot(const Model& model, InvariantEkfData& d, std::size_t leg, const Eigen::Vector3d& tip,
                     const FootVote& vote) {
  const StateEstimatorParams& p = model.params();
  const auto k = foot(leg);
  d.feet[leg] += model.dt() * vote.rolling;  // a round foot rolls: its centre moves, the contact point still
  const Rows hp = d.P.middleRows<3>(k) - d.P.middleRows<3>(kP);
  Eigen::Matrix3d s = hp.middleCols<3>(k) - hp.middleCols<3>(kP);
  s.diagonal().array() += p.foot_position_noise * p.foot_position_noise / vote.weight;
  const Eigen::Vector3d innovation = d.feet[leg] - d.position - d.attitude * tip;
  if (!correct(d, hp, s, innovation, p.innovation_gate, !p.feet_correct_heading)) {
    d.stance_time[leg] = 0.0;  // it slipped: it anchors again from where it is
    return false;
  }
  return true;
}

// Standing still, a gyro sample reads its bias: ν = b̂_g − ω̃ = ζ_g + noise.
void correctGyroBias(const Model& model, InvariantEkfData& d, const Eigen::Vector3d& gyro) {
  const double sigma = model.params().invariant.still_gyro_noise;
  const Rows hp = d.P.middleRows<3>(kBg);
  Eigen::Matrix3d s = hp.middleCols<3>(kBg);
  s.diagonal().array() += sigma * sigma;
  if (correct(d, hp, s, d.gyro_bias - gyro, model.params().innovation_gate)) ++d.still_samples;
}

}  // namespace

void resetInvariant(const InvariantEkfModel& model, InvariantEkfData& data, const plant::PlantState& state,
                    const MeasuredLegs& legs) {
  const StateEstimatorParams& p = model.params();
  data.attitude = state.imu.orientation.normalized().toRotationMatrix();
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const MeasuredLeg& leg : legs) mean += data.attitude * leg.tip / static_cast<double>(legs.size());
  data.position = Eigen::Vector3d(0.0, 0.0, model.robot().foot_radius - mean.z());
  data.velocity.setZero();
  data.gyro_bias.setZero();
  data.accel_bias.setZero();
  for (std::size_t i = 0; i < legs.size(); ++i) data.feet[i] = data.position + data.attitude * legs[i].tip;
  // The position is the frame's own and the heading the IMU's now; roll and
  // pitch are the IMU's within tilt_prior. A tilt error φ turns the true
  // body about the world's origin, so in the invariant error
  // ξ_p = δp + p̂ × φ: the position's covariance follows the tilt's.
  data.P.setZero();
  Eigen::Matrix3d tilt = Eigen::Matrix3d::Zero();
  tilt(0, 0) = tilt(1, 1) = p.invariant.tilt_prior * p.invariant.tilt_prior;
  const Eigen::Matrix3d lever = skew(data.position);
  data.P.block<3, 3>(kR, kR) = tilt;
  data.P.block<3, 3>(kP, kR) = lever * tilt;
  data.P.block<3, 3>(kR, kP) = tilt * lever.transpose();
  data.P.block<3, 3>(kP, kP) = lever * tilt * lever.transpose();
  data.P.block<3, 3>(kV, kV).diagonal().setConstant(p.foot_velocity_noise * p.foot_velocity_noise);
  data.P.block<3, 3>(kBg, kBg).diagonal().setConstant(p.invariant.gyro_bias_prior * p.invariant.gyro_bias_prior);
  data.P.block<3, 3>(kBa, kBa).diagonal().setConstant(p.invariant.accel_bias_prior * p.invariant.accel_bias_prior);
  for (std::size_t i = 0; i < legs.size(); ++i) holdFoot(model, data, i, legs[i].tip);
  data.stance_time.fill(0.0);
  data.stillness = Stillness{};
  data.last_imu_stamp = -1.0;
  data.still_samples = 0;
  data.body.valid = true;
}

void estimateInvariant(const InvariantEkfModel& model, InvariantEkfData& data, const plant::PlantState& state,
                       const MeasuredLegs& legs, const LegContacts& contacts) {
  if (!data.body.valid) resetInvariant(model, data, state, legs);
  const StateEstimatorParams& p = model.params();
  updateStillness(data.stillness, state.qd, contacts, data.stance_time, p.settle_time, p.still_joint_speed,
                  p.still_averaging, model.dt());
  if (state.imu.stamp != data.last_imu_stamp) {
    data.last_imu_stamp = state.imu.stamp;
    if (data.stillness.still_time >= 2.0 * p.still_averaging) correctGyroBias(model, data, state.imu.angular_velocity);
  }
  const Eigen::Vector3d omega = state.imu.angular_velocity - data.gyro_bias;
  FootVotes votes;
  const int outvoted = readFeet(model.robot(), data.stance_time, p.settle_time, model.dt(), state, legs, contacts,
                                data.attitude, omega, p.foot_velocity_noise, p.innovation_gate, p.slip_ratio,
                                votes);
  predict(model, data, omega, state.imu.linear_acceleration - data.accel_bias);
  int used = 0, down = 0;
  double depth = 0.0;
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    const Eigen::Vector3d& tip = legs[i].tip;
    const bool in_contact = contacts[i].probability > 0.5;
    if (in_contact) {
      depth += (data.attitude * tip).z();
      ++down;
    }
    data.stance_time[i] = in_contact ? data.stance_time[i] + model.dt() : 0.0;
    if (!votes[i].candidate) {
      holdFoot(model, data, i, tip);  // in the air, or still settling
    } else if (!votes[i].agrees) {
      data.stance_time[i] = 0.0;  // it slides against the others: it anchors again from where it stops
    } else if (correctWithFoot(model, data, i, tip, votes[i])) {
      ++used;
    }
  }
  data.P = 0.5 * (data.P + data.P.transpose()).eval();  // round-off must not break symmetry
  const Eigen::Quaterniond orientation = Eigen::Quaterniond(data.attitude).normalized();
  data.attitude = orientation.toRotationMatrix();  // and the products of rotations must stay one
  data.body.position = data.position;
  data.body.velocity = data.velocity;
  data.body.orientation = orientation;
  data.body.gyro_bias = data.gyro_bias;
  data.body.angular_velocity = state.imu.angular_velocity - data.gyro_bias;
  data.body.stance_legs = used;
  data.body.contact_legs = down;
  data.body.outvoted_legs = outvoted;
  data.body.height = down > 0 ? model.robot().foot_radius - depth / down : 0.0;
}

}  // namespace leggo::control
