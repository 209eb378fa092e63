#pragma once
// Parameters of the Locomotion Engine (config/controller.yaml, `locomotion`;
// the loader sets every field, so none restates the file's values here).

namespace leggo::locomotion {

/// How a swing meets ground that is not where the foothold was planned
/// (config/controller.yaml, `terrain_adaptation`; the closed loop only).
struct TerrainParams {
  double reach_depth = 0.0;  ///< m below its planned foothold a late foot keeps reaching for the ground
  double reach_speed = 0.0;  ///< m/s it reaches down at
  double touchdown_speed = 0.0;  ///< m/s a swing still moves down at as it reaches its foothold
  double contact_dwell = 0.0;  ///< s a contact must last before a swing takes it for the ground
  double late_after = 0.0;     ///< s after the planned touchdown with no contact before a foot reaches on down
  double posture_speed = 0.0;  ///< m/s a standing foot moves at to the height its ground asks
  double walk_plane_share = 0.0;     ///< of the walk plane's slope the body poses to (0: level)
  double walk_plane_max_tilt = 0.0;  ///< rad, the most the body tilts to it
  double walk_plane_time = 0.0;      ///< s, time constant the posed slope follows the fitted one with
  // The swing's apex from the ground found (swing_adaptation.hpp).
  double step_clearance = 0.0;   ///< m the apex clears the highest step found lately by
  double swing_height_max = 0.0; ///< m, the highest apex the adaptation and the stumble reflex ask for
  double step_memory = 0.0;      ///< s, time constant a step found is forgotten with on even ground
  // The stumble reflex (stumble.hpp).
  double stumble_lag = 0.0;      ///< m a swinging foot behind its command along its way that means it is blocked
  double stumble_dwell = 0.0;    ///< s that force must last
  double stumble_raise = 0.0;    ///< m a blocked swing's apex is raised by, per stumble
};

struct LocomotionParams {
  double swing_height = 0.0;          ///< m, foot clearance at mid-swing
  double step_frequency = 0.0;        ///< Hz, used until a command sets another
  double min_frequency = 0.0;         ///< Hz
  double max_frequency = 0.0;         ///< Hz
  double frequency_rate = 0.0;        ///< Hz/s, how fast the frequency may change
  double linear_acceleration = 0.0;   ///< m/s², limit on the commanded linear velocity
  double angular_acceleration = 0.0;  ///< rad/s², limit on the commanded yaw rate
  double linear_jerk = 0.0;           ///< m/s³, limit on the linear acceleration's rate
  double angular_jerk = 0.0;          ///< rad/s³, limit on the yaw acceleration's rate
  double transition_cycles = 0.0;     ///< step cycles a gait change blends over (≥ 1)
  double stride_margin = 0.0;         ///< share of the tip workspace one stance may use
  double speed_margin = 0.0;          ///< share of the joint-speed-limited top speed allowed
  double stance_height = 0.0;         ///< m, body above ground; 0 takes the robot's
  /// A command the step frequency cannot walk raises the frequency (up to
  /// max_frequency) instead of being scaled down at it. Not a file key: the
  /// closed-loop controller sets it, the paper's walks at the given frequency.
  bool adapt_frequency = false;
  /// Swings end on the contacts they are told of (setFoot): a foot down
  /// early is in stance, one not down at the planned touchdown reaches on
  /// down, and the next foothold is at the height the last one was found.
  /// Not a file key either: the closed loop sets it.
  bool adapt_terrain = false;
  TerrainParams terrain;
};

}  // namespace leggo::locomotion
