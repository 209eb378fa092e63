#pragma once
// Stance: a foot on the ground seen from a body moving with a planar twist.
// The foot is fixed in the world, so in the body frame it obeys
//     ṙ = −(v + ω × r),
// whose solution for a constant twist over an interval is exact and closed
// form: the body turns by θ = ω t and translates by d(t) = ∫ R(ωτ) v dτ, and
// the foot is r(t) = R(−θ) (r0 − d). No polynomial follows this arc when
// ω ≠ 0, so stance is integrated in closed form tick by tick (exact for a
// twist held over each tick) rather than fitted with a Bézier curve.

#include "leggo/trajectory/tip_state.hpp"

namespace leggo::trajectory {

/// Velocity the twist requires of a stance foot at r: −(v + ω × r).
Eigen::Vector3d stanceVelocity(const Twist& twist, const Eigen::Vector3d& r);

/// Acceleration of a stance foot at r moving at ṙ, for a twist changing at
/// `twist_rate` (v̇, ω̇): −(v̇ + ω̇ × r + ω × ṙ).
Eigen::Vector3d stanceAcceleration(const Twist& twist, const Twist& twist_rate,
                                   const Eigen::Vector3d& r, const Eigen::Vector3d& rdot);

/// Where a stance foot at r0 is after `dt` seconds of a constant twist.
/// Negative dt runs the motion backwards (used to place footholds).
Eigen::Vector3d flowStance(const Twist& twist, const Eigen::Vector3d& r0, double dt);

/// Full stance state after `dt` of a constant twist, from r0.
TipState stanceState(const Twist& twist, const Eigen::Vector3d& r0, double dt);

}  // namespace leggo::trajectory
