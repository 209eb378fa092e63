#pragma once
// Parameters of the Locomotion Engine (config/controller.yaml, `locomotion`).

namespace leggo::locomotion {

struct LocomotionParams {
  double swing_height = 0.1;          ///< m, foot clearance at mid-swing
  double step_frequency = 1.0;        ///< Hz, used until a command sets another
  double min_frequency = 0.25;        ///< Hz
  double max_frequency = 2.5;         ///< Hz
  double frequency_rate = 1.0;        ///< Hz/s, how fast the frequency may change
  double linear_acceleration = 1.0;   ///< m/s², limit on the commanded linear velocity
  double angular_acceleration = 2.0;  ///< rad/s², limit on the commanded yaw rate
  double transition_cycles = 1.0;     ///< step cycles a gait change blends over (≥ 1)
  double stride_margin = 0.8;         ///< share of the tip workspace one stance may use
  double speed_margin = 0.8;          ///< share of the joint-speed-limited top speed allowed
  double stance_height = 0.0;         ///< m, body above ground; 0 takes the robot's
};

}  // namespace leggo::locomotion
