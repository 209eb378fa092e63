#pragma once
// Track hold of the closed-loop controller: keeps the heading and the line
// the commanded twist walks, against the state estimate. Without it a
// velocity loop alone lets every disturbance (a rock under one foot, a push,
// a slipping foot) turn the robot and shift it sideways for good; the twist
// carries no memory of where the robot should be.
//
// A reference pose (x, y, ψ in the odometry frame) starts at the estimate
// when a command arrives and moves with the command as the limits scale it.
// The twist handed on is the command plus
//   ω_z  += Kψ (ψ_ref − ψ)                (clamped to ± max_yaw_rate)
//   v_xy += −Ky e_y n_ref, turned to the body frame (clamped to ± max_lateral_speed)
// with e_y the body's offset to the left of the reference track and n_ref
// the track's left normal. The track runs ahead of or behind the body as the
// speed ramps or is limited, so the error along it is dropped (the reference
// slides to the body's projection). Across it and in heading the reference
// stays put however far a kick took the body (an 8 cm step edge turned it
// 28°, measured): a proportional law has nothing to wind up, and a
// reference moved to meet the body would keep what the kick did.
// The correction is recomputed every update_interval and held between: the
// Locomotion Engine's twist ramp replans from rest on every new goal, and a
// goal that moved every tick would keep it at one tick's worth of
// acceleration (measured: 0.0125 m/s² instead of 1 m/s²).
// Core layer: no allocation, no I/O.

#include "leggo/control/state_estimator.hpp"
#include "leggo/trajectory/tip_state.hpp"

namespace leggo::control {

struct TrackHoldParams {
  // From config/controller.yaml's track_hold section (no defaults here).
  double heading_gain = 0.0;       ///< 1/s, heading error to yaw rate
  double cross_track_gain = 0.0;   ///< 1/s, sideways offset to sideways speed
  double max_yaw_rate = 0.0;       ///< rad/s, largest yaw-rate correction
  double max_lateral_speed = 0.0;  ///< m/s, largest sideways correction
  double update_interval = 0.0;    ///< s between corrections (held in between)
};

struct TrackHoldData {
  bool active = false;                   ///< a reference is being tracked
  double x = 0.0, y = 0.0, heading = 0.0;  ///< the reference pose (m, m, rad; odometry frame)
  double heading_error = 0.0;            ///< rad, ψ_ref − ψ
  double cross_track = 0.0;              ///< m, e_y
  trajectory::Twist correction;          ///< added to the command until the next update
  double since_update = 0.0;             ///< s since the correction was computed
};

/// The twist to walk this tick: `command` corrected towards the reference,
/// which first moves by `scale` × `command` over `dt` (scale: the share of
/// the command the limits let through). A zero command or an invalid
/// estimate drops the reference (and returns the command unchanged).
trajectory::Twist holdTrack(const TrackHoldParams& params, TrackHoldData& data, const BodyEstimate& estimate,
                            const trajectory::Twist& command, double scale, double dt);

}  // namespace leggo::control
