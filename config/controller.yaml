# Controller parameters. Every key is required unless marked optional.

locomotion:
  swing_height: 0.1          # m; assumed: a tenth of a metre clears rubble on flat runs
  step_frequency: 1.0        # Hz, paper: tripod at 1 Hz
  min_frequency: 0.25        # Hz
  max_frequency: 2.5         # Hz; assumed: above the 1.77 Hz the kinematic top speed needs
  frequency_rate: 1.0        # Hz/s; assumed: a full-range change takes a couple of seconds
  linear_acceleration: 1.0   # m/s²; assumed: 0 to 0.5 m/s in half a second, a tenth of g
  angular_acceleration: 2.0  # rad/s²; assumed: comparable tip accelerations at the feet
  transition_cycles: 1.0     # step cycles a gait change blends over
  stride_margin: 0.8         # assumed: leaves a fifth of the workspace for swing overshoot
  speed_margin: 0.8          # assumed: leaves a fifth of the joint speed for the swing's shape
  # stance_height: 0.39      # optional, m; absent: the robot description's stance.height
