#pragma once
// A swing's apex from the ground the feet have found (the closed loop's
// proactive half of the climbing issue; the stumble reflex, stumble.hpp, is
// the reactive half). The feet's last grounds (touchdown heights, level
// frame) are fitted with the walk plane; what the plane does not explain —
// the spread of the grounds about it — is the step the terrain puts between
// one foothold and the next: on a ramp none, on stairs about one riser, on
// rocks about a rock. The highest step found lately, held and forgotten with
// a time constant on even ground, sets the apex: the flat-ground swing
// height, or the step plus a clearance where that is higher, up to the most
// the legs reach. On even ground (spread + clearance ≤ swing height) the
// apex is the swing height exactly, so flat walks are unchanged.
// Core layer: fixed-size arithmetic, no allocation.

#include <Eigen/Core>
#include <array>

#include "leggo/locomotion/locomotion_params.hpp"
#include "leggo/locomotion/walk_plane.hpp"
#include "leggo/model/robot_model.hpp"

namespace leggo::locomotion {

/// m: the largest less the smallest height of the points (level frame,
/// z the ground) about the least-squares plane through them. 0 for points
/// that span no plane.
double groundStep(const std::array<Eigen::Vector3d, model::kNumLegs>& points);
/// The same about a plane already fitted through them (the engine fits one
/// a tick for the walk plane and the step).
double groundSpread(const std::array<Eigen::Vector3d, model::kNumLegs>& points, const WalkPlane& plane);

/// The step remembered: a new step higher than the one held replaces it;
/// otherwise the held one decays towards the new one with time constant
/// `memory` (s) over `dt`.
double rememberStep(double held, double found, double memory, double dt);

/// m above the higher of liftoff point and foothold: swing_height, or
/// `step` + step_clearance where that is higher, at most swing_height_max;
/// plus `raise` (a stumbled swing's), again at most swing_height_max.
double adaptedApex(double swing_height, const TerrainParams& terrain, double step, double raise);

}  // namespace leggo::locomotion
