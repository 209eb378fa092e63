#include "leggo/control/state_estimator.hpp"

#include <Eigen/LU>

#include "leggo/control/foot_consensus.hpp"

namespace leggo::control {

namespace {

constexpr int kN = StateEstimatorModel::kStates;
constexpr Eigen::Index kP = 0;  // position block
constexpr Eigen::Index kV = 3;  // velocity block
constexpr Eigen::Index foot(std::size_t leg) { return 6 + 3 * static_cast<Eigen::Index>(leg); }
constexpr Eigen::Index kPsi = StateEstimatorModel::kHeading;
constexpr Eigen::Index kB = StateEstimatorModel::kYawBias;

/// ẑ × v: how a world vector turns with the heading.
Eigen::Vector3d turned(const Eigen::Vector3d& v) { return {-v.y(), v.x(), 0.0}; }

/// How a heading error enters the feet's corrections: fully where the feet
/// may turn the heading, not at all where the gyro carries it. Held as a
/// consider state instead, its covariance still tied the feet's corrections
/// to the heading, and what the feet read of it (which drifts, the reason
/// they may not turn it) went into the position and velocity as sideways
/// motion, up to nearly 1 % of the distance walked (development seeds,
/// docs/design/state-estimation.md, "Whose heading").
double headingCoupling(const StateEstimatorParams& p) { return p.feet_correct_heading ? 1.0 : 0.0; }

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
  data.P.diagonal().segment<3 * model::kNumLegs>(foot(0)).setConstant(p.foot_position_noise * p.foot_position_noise);
  // The heading is the frame's own (the IMU's now); the bias is what standing still has not yet measured.
  data.P(kB, kB) = p.yaw_bias_prior * p.yaw_bias_prior;
  data.body.valid = true;
}

namespace {

// The Kalman correction for a 3-row measurement z = H x + noise whose
// H P (3 × N) and innovation covariance S are at hand: exact, as P is
// symmetric (P Hᵀ = (H P)ᵀ).
// Returns false, changing nothing, for an innovation beyond the gate (its
// squared Mahalanobis length): a foot slipping or bouncing, not noise.
// Unless the feet may turn the heading, nothing ties a correction to ψ and
// b (headingCoupling: their rows of H P are zero), so they stay as the gyro
// and the still mean left them.
bool correct(const StateEstimatorParams& p, StateEstimatorData& d, const Rows& hp, const Eigen::Matrix3d& s,
             const Eigen::Vector3d& innovation) {
  const Eigen::Matrix3d s_inv = s.inverse();
  if (innovation.dot(s_inv * innovation) > p.innovation_gate) return false;
  const Eigen::Matrix<double, kN, 3> gain = hp.transpose() * s_inv;
  d.x.noalias() += gain * innovation;
  d.P.noalias() -= gain * hp;
  d.P = 0.5 * (d.P + d.P.transpose()).eval();  // round-off must not break symmetry
  return true;
}

// p += v dt + ½ a dt², v += a dt, ψ −= b dt; F = I but for F(p, v) = dt I,
// F(v, ψ) = dt ẑ × (R f_imu) (a heading error turns the specific force;
// only where the feet may turn the heading, headingCoupling) and
// F(ψ, b) = −dt. Each row of F P takes rows of P not yet changed, and so
// does each column of (F P) Fᵀ, so both are done in place.
void predict(const StateEstimatorModel& model, StateEstimatorData& data, const Eigen::Matrix3d& r,
             const plant::ImuSample& imu) {
  const StateEstimatorParams& p = model.params();
  const double dt = model.dt();
  const Eigen::Vector3d specific = r * imu.linear_acceleration;
  const Eigen::Vector3d a = specific - Eigen::Vector3d(0.0, 0.0, model::kGravity);
  const Eigen::Vector3d turn = headingCoupling(p) * dt * turned(specific);
  data.x.segment<3>(kP) += dt * data.x.segment<3>(kV) + 0.5 * dt * dt * a;
  data.x.segment<3>(kV) += dt * a;
  data.x(kPsi) -= dt * data.x(kB);
  data.P.middleRows<3>(kP) += dt * data.P.middleRows<3>(kV);
  data.P.middleRows<3>(kV) += turn * data.P.row(kPsi);
  data.P.row(kPsi) -= dt * data.P.row(kB);
  data.P.middleCols<3>(kP) += dt * data.P.middleCols<3>(kV);
  data.P.middleCols<3>(kV) += data.P.col(kPsi) * turn.transpose();
  data.P.col(kPsi) -= dt * data.P.col(kB);
  const double q_v = p.acceleration_noise * p.acceleration_noise * dt;
  data.P.diagonal().segment<3>(kP).array() += q_v * dt * dt / 3.0;  // the integrated velocity noise
  data.P.diagonal().segment<3>(kV).array() += q_v;
  data.P.diagonal().segment<3 * model::kNumLegs>(foot(0)).array() += p.foot_drift * p.foot_drift * dt;
  data.P(kPsi, kPsi) += p.heading_noise * p.heading_noise * dt;
  data.P(kB, kB) += p.yaw_bias_drift * p.yaw_bias_drift * dt;
}

// A foot in the air, or still settling into the ground, is where the leg
// holds it, f = p + R r: its state and covariance are those of that sum,
// R's heading error included (so it lands where the body thinks it is, and
// its first correction starts from there).
void holdFoot(const StateEstimatorModel& model, StateEstimatorData& data, std::size_t leg, const Eigen::Matrix3d& r,
              const Eigen::Vector3d& tip) {
  const double sigma = model.params().foot_position_noise;
  const auto k = foot(leg);
  const Eigen::Vector3d reach = r * tip;
  const Eigen::Vector3d with_heading = headingCoupling(model.params()) * turned(reach);  // ∂f/∂ψ
  data.x.segment<3>(k) = data.x.segment<3>(kP) + reach;
  data.P.middleRows<3>(k) = data.P.middleRows<3>(kP) + with_heading * data.P.row(kPsi);
  data.P.middleCols<3>(k) = data.P.middleCols<3>(kP) + data.P.col(kPsi) * with_heading.transpose();
  data.P.block<3, 3>(k, k).diagonal().array() += sigma * sigma;
}

// Where this tick's attitude and angular velocity were taken: the heading
// and bias states they used (the corrections move both).
struct Linearization {
  double heading = 0.0;
  double bias = 0.0;
};

// The corrections a standing foot gives; false if either was refused. With
// R built on ψ₀ and ω on b₀, the kinematics give R r = Rz(ψ₀ − ψ)(f − p)
// and R(ω × r + J q̇) turned likewise and off by (b − b₀) ẑ × R r.
bool correctWithFoot(const StateEstimatorModel& model, StateEstimatorData& data, std::size_t leg,
                     const Eigen::Matrix3d& r, const Linearization& at, const Eigen::Vector3d& tip,
                     const FootVote& vote) {
  const StateEstimatorParams& p = model.params();
  const auto k = foot(leg);
  // A round foot rolls: its centre moves, the contact point still.
  data.x.segment<3>(k) += model.dt() * vote.rolling;
  // Position: R r_i = (f_i − p) − (ψ − ψ₀) ẑ × (f_i − p).
  const Eigen::Vector3d reach = data.x.segment<3>(k) - data.x.segment<3>(kP);
  const double coupling = headingCoupling(p);
  const Eigen::Vector3d h_psi = -coupling * turned(reach);
  Rows hp = data.P.middleRows<3>(k) - data.P.middleRows<3>(kP) + h_psi * data.P.row(kPsi);
  Eigen::Matrix3d s = hp.middleCols<3>(k) - hp.middleCols<3>(kP) + hp.col(kPsi) * h_psi.transpose();
  s.diagonal().array() += p.foot_position_noise * p.foot_position_noise / vote.weight;
  const Eigen::Vector3d predicted = reach + (data.x(kPsi) - at.heading) * h_psi;
  if (!correct(p, data, hp, s, r * tip - predicted)) {
    // The foot is no longer where it stood (it slipped): it anchors again from where it is.
    data.stance_time[leg] = 0.0;
    return false;
  }
  // Velocity: a foot still but for its rolling, v = v_roll − R (ω × r_i + J q̇).
  // Measured: v − (ψ − ψ₀) ẑ × v − (b − b₀) ẑ × R r_i.
  const Eigen::Vector3d v = data.x.segment<3>(kV);
  const Eigen::Vector3d h_vpsi = -coupling * turned(v), h_vb = -coupling * turned(r * tip);
  hp = data.P.middleRows<3>(kV) + h_vpsi * data.P.row(kPsi) + h_vb * data.P.row(kB);
  s = hp.middleCols<3>(kV) + hp.col(kPsi) * h_vpsi.transpose() + hp.col(kB) * h_vb.transpose();
  s.diagonal().array() += p.foot_velocity_noise * p.foot_velocity_noise / vote.weight;
  const Eigen::Vector3d v_predicted = v + (data.x(kPsi) - at.heading) * h_vpsi + (data.x(kB) - at.bias) * h_vb;
  return correct(p, data, hp, s, vote.velocity - v_predicted);
}

// The IMU's attitude turned by the heading taken off it: the still-mean
// bias's integral and the filter's ψ.
Eigen::Quaterniond attitude(const StateEstimatorData& data, const plant::ImuSample& imu) {
  const double heading = data.heading_correction + data.x(kPsi);
  return (Eigen::Quaterniond(Eigen::AngleAxisd(heading, Eigen::Vector3d::UnitZ())) * imu.orientation).normalized();
}

/// The gyro's bias, body frame: the still mean and the filter's vertical b.
Eigen::Vector3d gyroBias(const StateEstimatorData& data, const Eigen::Matrix3d& r) {
  return data.gyro_bias + r.row(2).transpose() * data.x(kB);
}

// The IMU's attitude with its heading's bias integral taken off; measures
// the bias on each new IMU sample while the robot stands still.
Eigen::Quaterniond correctedAttitude(const StateEstimatorModel& model, StateEstimatorData& data,
                                     const plant::PlantState& state, const LegContacts& contacts) {
  const plant::ImuSample& imu = state.imu;
  const StateEstimatorParams& p = model.params();
  updateStillness(data.stillness, state.qd, contacts, data.stance_time, p.settle_time, p.still_joint_speed,
                  p.still_averaging, model.dt());
  if (imu.stamp != data.last_imu_stamp) {
    data.last_imu_stamp = imu.stamp;
    const bool still = data.stillness.still_time >= 2.0 * p.still_averaging;
    if (!still && data.still_samples > 0) data.first_stand = false;
    if (still) {
      ++data.still_samples;
      const Eigen::Vector3d step = (imu.angular_velocity - data.gyro_bias) / static_cast<double>(data.still_samples);
      data.gyro_bias += step;
      // The first stand's mean is the bias the IMU's heading has carried
      // since the start, settling included (before the mean existed, or while
      // it held fewer samples): the change is taken off all of that time, not
      // from now on only. Later stands follow a bias that may have wandered.
      if (data.first_stand) data.heading_correction -= (imu.orientation * step).z() * data.bias_integrated;
      // The mean is the whole bias: the filter's b starts again from it.
      data.x(kB) = 0.0;
      data.P.row(kB).setZero();
      data.P.col(kB).setZero();
      data.P(kB, kB) = model.params().yaw_bias_prior * model.params().yaw_bias_prior;
    }
  }
  data.heading_correction -= (imu.orientation * data.gyro_bias).z() * model.dt();
  data.bias_integrated += model.dt();
  return attitude(data, imu);
}

}  // namespace

void estimateState(const StateEstimatorModel& model, StateEstimatorData& data, const plant::PlantState& state,
                   const MeasuredLegs& legs, const LegContacts& contacts) {
  if (!data.body.valid) resetEstimate(model, data, state, legs);
  const Eigen::Quaterniond orientation = correctedAttitude(model, data, state, contacts);
  const Eigen::Matrix3d r = orientation.toRotationMatrix();
  const Linearization at{data.x(kPsi), data.x(kB)};
  const Eigen::Vector3d omega = state.imu.angular_velocity - gyroBias(data, r);
  FootVotes votes;
  const StateEstimatorParams& p = model.params();
  const int outvoted = readFeet(model.robot(), data.stance_time, p.settle_time, model.dt(), state, legs, contacts, r,
                                omega, p.foot_velocity_noise, p.innovation_gate, p.slip_ratio, votes);
  predict(model, data, r, state.imu);
  int used = 0, down = 0;
  double depth = 0.0;
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    const Eigen::Vector3d& tip = legs[i].tip;
    const bool in_contact = contacts[i].probability > 0.5;
    if (in_contact) {
      depth += (r * tip).z();
      ++down;
    }
    data.stance_time[i] = in_contact ? data.stance_time[i] + model.dt() : 0.0;
    if (!votes[i].candidate) {
      holdFoot(model, data, i, r, tip);  // in the air, or still settling
    } else if (!votes[i].agrees) {
      data.stance_time[i] = 0.0;  // it slides against the others: it anchors again from where it stops
    } else if (correctWithFoot(model, data, i, r, at, tip, votes[i])) {
      ++used;
    }
  }
  data.body.position = data.x.segment<3>(kP);
  data.body.velocity = data.x.segment<3>(kV);
  // The attitude and rate with this tick's heading and bias corrections.
  data.body.orientation = attitude(data, state.imu);
  const Eigen::Matrix3d corrected = data.body.orientation.toRotationMatrix();
  data.body.gyro_bias = gyroBias(data, corrected);
  data.body.angular_velocity = state.imu.angular_velocity - data.body.gyro_bias;
  data.body.stance_legs = used;
  data.body.contact_legs = down;
  data.body.outvoted_legs = outvoted;
  data.body.height = down > 0 ? model.robot().foot_radius - depth / down : 0.0;
}

}  // namespace leggo::control
