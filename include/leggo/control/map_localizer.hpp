#pragma once
// Pose corrections from outside — a SLAM's pose of the body in its map,
// delivered late by up to a few hundred milliseconds — fused loosely, the
// way REP 105 arranges the frames: the odometry (the state estimate) stays
// continuous and is never corrected; what the corrections estimate is the
// map → odom transform T = (tx, ty, θ), the odometry's drift so far. The
// body's pose in the map is T applied to the odometry now.
//
//   history   every tick the odometry pose (x, y, ψ) is kept, kHistory ticks
//             of it; a correction taken at time s is set against the
//             odometry pose at s (interpolated between the two ticks around
//             it), so its latency costs nothing: T itself changes between s
//             and now only by the drift, which the prediction allows for.
//   measure   z = T_map←body(s) · T_odom←body(s)⁻¹:
//               θ_z = ψ_map − ψ_odom,  t_z = p_map − R(θ_z) p_odom;
//             its covariance J Σ Jᵀ, with Σ the correction's (x, y, yaw) and
//             J = ∂z/∂(x, y, ψ)_map (a yaw error swings t_z by R′(θ_z) p_odom).
//   predict   T random-walks between corrections as the odometry drifts:
//             with the motion it measures, P += diag(q_p² s, q_p² s,
//             q_ψ² s + q_turn² |Δψ|) for s metres walked and |Δψ| turned
//             (counted in steps of a centimetre or a hundredth of a radian,
//             so that a standing estimate's jitter adds nothing), and with
//             time, P_ψψ += q_gyro² dt (the gyro's bias wanders even while
//             the robot stands). Odometry drifts with the distance walked,
//             not the time: a robot standing still gains no error, and its
//             transform averages every correction it is given then.
//   correct   a Kalman update of T with z (3 × 3), the yaw innovation wrapped.
//   refuse    and count: a value that is not finite; a covariance that is not
//             symmetric positive definite; a stamp ahead of now by more than
//             max_future, or older than max_latency or the history; a pose
//             farther than max_jump from where the body was then believed to
//             be in the map. The robot walks on its own estimate.
//
// Before any transform (setMapTransform or a first correction) the map
// pose is the odometry itself. Core layer: fixed size once built, no
// allocation or I/O; a tick's recordOdometry() and a correction's
// fuseCorrection() (a 12-step bisection of the history) allocate, throw and
// log nothing.

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <string_view>
#include <vector>

#include "leggo/control/state_estimator.hpp"

namespace leggo::control {

struct MapLocalizerParams {
  // From config/controller.yaml's localization section (no defaults here).
  bool enabled = false;         ///< off: corrections are ignored, the map pose is the odometry
  double max_latency = 0.0;     ///< s, the oldest correction taken
  double max_future = 0.0;      ///< s a correction's stamp may lie ahead of now (clock offset)
  double max_jump = 0.0;        ///< m, farthest a correction may lie from the pose believed
  double position_drift = 0.0;  ///< m/√m walked, the odometry's drift against the map, per axis
  double yaw_drift = 0.0;       ///< rad/√m walked, its heading's
  double turn_drift = 0.0;      ///< rad/√rad turned, its heading's
  double gyro_drift = 0.0;      ///< rad/√s, its heading's with time (the gyro's bias wandering)
};

/// A pose of the body in the map, as a SLAM reports it.
struct PoseCorrection {
  double stamp = 0.0;      ///< s, when the pose was taken, on the controller's clock
  double x = 0.0, y = 0.0;  ///< m, map frame
  double yaw = 0.0;        ///< rad
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();  ///< of (x, y, yaw): m², m·rad, rad²
};

/// What became of a correction.
enum class CorrectionResult { Fused, Disabled, NotFinite, NotPositiveDefinite, FromTheFuture, TooOld, Jump };
inline constexpr std::size_t kCorrectionResults = 7;
/// "fused", "disabled", "not_finite", …: the metrics' and the logs' names.
std::string_view toString(CorrectionResult result);

struct MapLocalizerData {
  /// Ticks of odometry kept: 5 s at 800 Hz (the load check keeps
  /// max_latency within it at the control rate).
  static constexpr std::size_t kHistory = 4096;
  /// The odometry's motion is counted into P in steps of this much walked
  /// (m) or turned (rad): more than a standing estimate's jitter.
  static constexpr double kWalkStep = 0.01, kTurnStep = 0.01;
  MapLocalizerData() : history(kHistory) {}

  struct Sample {
    double t = 0.0, x = 0.0, y = 0.0, yaw = 0.0;  ///< s, m, m, rad: the odometry's pose
  };
  std::vector<Sample> history;  ///< a ring, `newest` the latest of `count`
  std::size_t newest = 0, count = 0;
  Eigen::Vector3d transform = Eigen::Vector3d::Zero();  ///< (tx, ty, θ): map ← odom, m, m, rad
  Eigen::Matrix3d P = Eigen::Matrix3d::Zero();          ///< its covariance
  Sample counted_to;  ///< the odometry pose up to which its motion has grown P
  bool localized = false;  ///< a transform is set (setMapTransform or a first correction)
  std::array<long, kCorrectionResults> counts{};  ///< corrections, by what became of them
  double last_innovation = 0.0;  ///< m, the last fused correction from where the body was believed to be in the map
};

/// Set T so that the body's odometry pose now (`estimate`) is `map_pose`
/// (x, y, yaw) in the map, with `covariance` — an initial pose.
void setMapTransform(MapLocalizerData& data, const BodyEstimate& estimate, const Eigen::Vector3d& map_pose,
                     const Eigen::Matrix3d& covariance);

/// Each tick, with the estimate just made at time `t` (s): into the history,
/// and T's covariance grown by the drift since the last (the time's, and the
/// motion's once it makes a step).
void recordOdometry(const MapLocalizerParams& params, MapLocalizerData& data, double t, const BodyEstimate& estimate);

/// A correction, at time `now` (s): fused, or refused and counted.
CorrectionResult fuseCorrection(const MapLocalizerParams& params, MapLocalizerData& data, const PoseCorrection& c,
                                double now);

/// The estimate in the map frame: position, velocity and orientation turned
/// and moved by T (the estimate itself before any transform).
BodyEstimate inMap(const MapLocalizerData& data, const BodyEstimate& estimate);

}  // namespace leggo::control
