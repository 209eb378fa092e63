#pragma once
// The stumble reflex's test: a swinging foot is blocked when the measured
// foot (the encoders' forward kinematics) falls behind the commanded one
// along the swing's horizontal way — from where the swing left the ground
// to its foothold — by more than `stumble_lag`, for `stumble_dwell`. A foot
// in free flight trails its command by the impedance loop's tracking error
// alone (up to 3 cm on a 0.3 m/s stair climb, development seeds); one whose
// toe meets a riser or a rock's face stops while its command goes on
// (4.6-5.6 cm within the same swings). The ground force the contact
// detector estimates was tried first and left: its horizontal part fired on
// free swings down stairs (docs/design/climbing.md). What the engine does
// then — raise the swing and retry from where the foot is — is in
// locomotion_engine.hpp. Core layer: arithmetic only.

#include <Eigen/Core>

namespace leggo::locomotion {

/// m: how far `measured` is behind `commanded` along the horizontal
/// direction from `liftoff` to `foothold` (positive: behind); 0 when the two
/// are less than a millimetre apart horizontally (a swing in place has no
/// way to be blocked on).
double lagAlongSwing(const Eigen::Vector3d& commanded, const Eigen::Vector3d& measured, const Eigen::Vector3d& liftoff,
                     const Eigen::Vector3d& foothold);

/// How long the foot has been held back: `held` + dt while `lag` is above
/// `threshold`, else 0.
double blockedTime(double held, double lag, double threshold, double dt);

}  // namespace leggo::locomotion
