# Controller parameters. Every key is required unless marked optional.

control_rate: 800            # Hz, paper: the control stack runs at 800 Hz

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

tip_controller:
  impedance:                 # task frame = body frame axes x, y, z
    # assumed: within the 3000-8000 N/m that walked a Bruce-like model in
    # MuJoCo (DESIGN.md); below ~1000 N/m the body pitches over, above
    # ~12000 N/m it bounces at touchdown.
    kp: [5000, 5000, 5000]   # N/m
    kv: [300, 300, 300]      # N·s/m; assumed: 200-400 worked, 600 chatters at 800 Hz
  inverse_dynamics: true     # paper: feed-forward ID torques
  stance_forces: true        # paper: stance force solver feed-forward
  load_transition: 0.0       # paper-faithful: a foot's load switches at touchdown and liftoff
  payload: 0.0               # kg carried by the body on top of the robot's mass
  solver:
    damping: 1.0e-4          # assumed: small enough that 3+ feet meet the wrench to 1e-3
    tolerance: 1.0e-3        # N and N·m
    friction: 0.8            # assumed: rubber feet on concrete or rock
