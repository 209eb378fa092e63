#pragma once
// Kinematics of one coxa–femur–tibia leg. Pure functions of (const LegModel&,
// inputs): no allocation, no exceptions, no I/O — they run inside the 800 Hz tick.
//
// Joint conventions (leg frame: x along the coxa at q1 = 0, z up):
//   q1 coxa  — yaw about the leg frame's z axis (right-handed, so positive q1
//              swings a left leg's tip backward and a right leg's tip forward);
//   q2 femur — pitch of the femur above horizontal (positive lifts the knee);
//   q3 tibia — knee bend, the tibia's angle below the femur's line (positive
//              folds the tibia down; Bruce stands with q3 near pi/2).
// Tip in the leg frame: r = l1 + l2 cos q2 + l3 cos(q2 - q3),
//                       p = (r cos q1, r sin q1, l2 sin q2 + l3 sin(q2 - q3)).

#include <Eigen/Core>
#include <string_view>

#include "leggo/model/robot_model.hpp"

namespace leggo::model {

using JointVector = Eigen::Vector3d;  ///< (coxa, femur, tibia)

enum class IkStatus : unsigned char {
  Ok,             ///< exact solution inside the joint limits
  OutOfReach,     ///< target beyond the chain's reach: nearest reachable point returned
  JointLimited,   ///< reachable only outside the limits: nearest feasible point returned
  InvalidTarget,  ///< NaN or infinite target: a safe mid-range posture returned
};
std::string_view toString(IkStatus status);

struct IkResult {
  JointVector q = JointVector::Zero();  ///< always finite and inside the joint limits
  IkStatus status = IkStatus::Ok;
  double error = 0.0;  ///< m, distance from the returned tip to the target (0 when exact)
};

enum class VelocityStatus : unsigned char {
  Ok,
  NearSingular,  ///< Jacobian badly conditioned: damped least squares used
  Invalid,       ///< NaN/inf input: zero velocities returned
};

/// The rotation from the leg frame (the body's turned by the mount's yaw) to
/// the body frame, and back.
Eigen::Matrix3d legToBody(const LegModel& leg);
Eigen::Matrix3d bodyToLeg(const LegModel& leg);

/// Foot centre in the leg frame (origin at the coxa pivot).
Eigen::Vector3d tipInLegFrame(const LegModel& leg, const JointVector& q);
/// Foot centre in the body frame.
Eigen::Vector3d tipPosition(const LegModel& leg, const JointVector& q);
/// d(tip in body frame)/dq, 3×3.
Eigen::Matrix3d tipJacobian(const LegModel& leg, const JointVector& q);
/// Both at once (they share their sines and cosines).
void tipPositionAndJacobian(const LegModel& leg, const JointVector& q, Eigen::Vector3d& tip,
                            Eigen::Matrix3d& jacobian);

/// Sines and cosines of a leg's joint angles, for calls that share them.
struct LegTrig {
  double c1, s1, c2, s2, c23, s23;  ///< of q1, q2 and q2 − q3
  explicit LegTrig(const JointVector& q);
};
Eigen::Matrix3d tipJacobian(const LegModel& leg, const LegTrig& trig);
Eigen::Vector3d tipJacobianRateTimesQd(const LegModel& leg, const LegTrig& trig, const JointVector& qd);

/// J̇(q, q̇) q̇ in the body frame: the tip acceleration at zero joint
/// acceleration (so that ẍ = J q̈ + J̇ q̇). Closed form.
Eigen::Vector3d tipJacobianRateTimesQd(const LegModel& leg, const JointVector& q, const JointVector& qd);

/// The tibia's (and so the foot's) angular velocity relative to the body,
/// body frame: the coxa turns it about the leg's vertical, femur and tibia
/// pitch it about the coxa's horizontal axis, at q̇2 − q̇3. A round foot
/// rolling on the ground moves its centre by this rate × (radius × normal).
Eigen::Vector3d tibiaAngularVelocity(const LegModel& leg, const JointVector& q, const JointVector& qd);

/// Analytic inverse kinematics on the knee-up branch (q3 > 0), the one Bruce
/// stands in. Never returns NaN; never leaves the joint limits.
IkResult inverseKinematics(const LegModel& leg, const Eigen::Vector3d& target_body);

/// Whether inverseKinematics() would find an exact solution inside the
/// joint limits, without computing the nearest feasible point when not
/// (the cheap test for workspace searches).
bool reachable(const LegModel& leg, const Eigen::Vector3d& target_body);

/// Joint velocities that produce `tip_velocity_body` at configuration q.
VelocityStatus jointVelocities(const LegModel& leg, const JointVector& q,
                               const Eigen::Vector3d& tip_velocity_body, JointVector& qd);

/// The same from a Jacobian already at hand (J = tipJacobian(leg, q)).
VelocityStatus jointVelocities(const Eigen::Matrix3d& jacobian, const Eigen::Vector3d& tip_velocity_body,
                               JointVector& qd);

/// Clamp each joint to its position limits.
JointVector clampToLimits(const LegModel& leg, const JointVector& q);
bool withinLimits(const LegModel& leg, const JointVector& q, double tolerance = 0.0);

}  // namespace leggo::model
