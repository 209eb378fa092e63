#pragma once
// Body state estimation with a contact-aided invariant EKF (the filter of
// Hartley et al., "Contact-aided invariant extended Kalman filtering for
// robot state estimation", IJRR 2020), for six legs, run every control tick.
// The alternative to the linear KF of state_estimator.hpp, chosen by
// `state_estimator.filter` in the controller file; both fill a BodyEstimate.
//
//   state      X = (R, v, p, d₁ … d₆), the body's attitude, velocity and
//              position and the six feet, world frame, as one element of
//              the matrix Lie group SE₈(3); and the IMU's biases (b_g, b_a)
//              beside it. Unlike the linear KF, the attitude is the filter's
//              own: the gyro integrated and corrected by gravity and the
//              feet; the IMU's own attitude (its AHRS) only starts it.
//   error      right-invariant, η = X̂ X⁻¹ ≈ exp(ξ), ξ = (φ, ξ_v, ξ_p, ξ_d…)
//              in ℝ²⁷, with the biases' errors ζ = b̂ − b beside (33 numbers).
//              Its linearised dynamics do not depend on the estimate but
//              through the biases (ξ̇_v = g× φ, ξ̇_p = ξ_v, …), which is what
//              makes the filter consistent where an EKF on (R, v, p) is not.
//   predict    R ← R Exp(ω dt), v ← v + (R a + g) dt, p ← p + v dt + ½ (R a + g) dt²,
//              ω and a the newest 100 Hz gyro and specific-force sample
//              (held between samples) less the biases; a standing foot
//              random-walks (slip), a foot in the air or settling is where
//              the leg holds it (d = p + R r; its error is then exactly ξ_p);
//   correct    a foot in contact (the detector's probability above one
//              half) for longer than the settling time: its kinematic
//              position r = Rᵀ (d − p) + noise, a left-invariant observation
//              whose Jacobian H (−I at p, I at the foot) is constant; gated on
//              its innovation as the linear KF's (a refused foot slipped and
//              anchors again); the correction X ← exp(δ) X, b ← b + δ_b;
//              while the robot stands still (every foot down, every joint
//              still), each new gyro sample measures b_g (the body cannot
//              turn).
// A round foot rolls: its centre moves at ω_foot × (ρ up), as in the linear
// KF; the feet's vote and their weighting by contact probability are the
// linear KF's too. The heading is unobservable (no magnetometer), and
// random-walks. Unless `feet_correct_heading`, the world-vertical rotation
// error and the gyro's bias about the body's vertical (near enough the
// world's for a walking body) are consider states: the feet's corrections
// leave them to the gyro and the still updates. Roll
// and pitch are observable through gravity, but a tilt error is told from
// the velocity's random walk only after about q / σ², q the acceleration
// noise's density (invariant_ekf.accel_noise): its own key, as the linear
// KF's acceleration_noise (0.5 m/s²/√Hz, a margin for its translation) would
// leave the tilt to the gyro for minutes.
//
// Core layer: no MuJoCo, no I/O. estimateInvariant() allocates, throws and logs nothing.

#include <Eigen/Core>
#include <array>

#include "leggo/control/contact_detector.hpp"
#include "leggo/control/measured_legs.hpp"
#include "leggo/control/state_estimator.hpp"
#include "leggo/control/stillness.hpp"
#include "leggo/model/robot_model.hpp"
#include "leggo/plant/plant_state.hpp"

namespace leggo::control {

/// The filter's model is the linear KF's: the robot, the state_estimator
/// section (its shared keys and its `invariant_ekf` part), the control period.
using InvariantEkfModel = StateEstimatorModel;

/// The layout of the error state (ξ_R, ξ_v, ξ_p, ξ_d…, ζ_g, ζ_a).
namespace invariant_ekf {
inline constexpr int kStates = 9 + 3 * model::kNumLegs + 6;
inline constexpr int kAttitude = 0, kVelocity = 3, kPosition = 6, kFeet = 9;
inline constexpr int kGyroBias = kFeet + 3 * model::kNumLegs;
inline constexpr int kAccelBias = kGyroBias + 3;
}  // namespace invariant_ekf

struct InvariantEkfData {
  using Covariance = Eigen::Matrix<double, invariant_ekf::kStates, invariant_ekf::kStates>;
  Eigen::Matrix3d attitude = Eigen::Matrix3d::Identity();  ///< R, body to world
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();      ///< m/s, world
  Eigen::Vector3d position = Eigen::Vector3d::Zero();      ///< m, body origin, world (odometry) frame
  std::array<Eigen::Vector3d, model::kNumLegs> feet{};     ///< m, foot centres, world
  Eigen::Vector3d gyro_bias = Eigen::Vector3d::Zero();     ///< rad/s, body frame
  Eigen::Vector3d accel_bias = Eigen::Vector3d::Zero();    ///< m/s², body frame
  Covariance P = Covariance::Zero();                       ///< of (ξ, ζ)
  std::array<double, model::kNumLegs> stance_time{};       ///< s each foot has been in contact
  Stillness stillness;
  double last_imu_stamp = -1.0;  ///< s, of the newest IMU sample used
  long still_samples = 0;        ///< gyro samples that measured the bias while still
  BodyEstimate body;
};

/// Starts the filter where the robot stands, as resetEstimate() does: the
/// body above the odometry frame's origin on the ground, the attitude the
/// IMU's, at rest, the biases unknown within their priors.
void resetInvariant(const InvariantEkfModel& model, InvariantEkfData& data, const plant::PlantState& state,
                    const MeasuredLegs& legs);

/// One tick: the measured state, the legs' kinematics at it and the contact
/// detector's verdicts.
void estimateInvariant(const InvariantEkfModel& model, InvariantEkfData& data, const plant::PlantState& state,
                       const MeasuredLegs& legs, const LegContacts& contacts);

}  // namespace leggo::control
