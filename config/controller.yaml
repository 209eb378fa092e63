# Controller parameters. Every key is required unless marked optional; each
# key's type, range and meaning: docs/reference/controller.md (generated).
# Why each value: docs/design/controller-parameters.md, section by section.

# paper: the paper's open-loop controller; closed_loop: it plus body feedback,
# track hold, frequency raising and terrain adaptation (docs/design/closed-loop.md).
mode: closed_loop            # assumed: the default since the closed loop landed; the paper suite runs both

control_rate: 800            # Hz, paper: the control stack runs at 800 Hz

locomotion:
  swing_height: 0.1          # m; assumed: a tenth of a metre clears rubble on flat runs
  step_frequency: 1.0        # Hz, paper: tripod at 1 Hz
  min_frequency: 0.25        # Hz; assumed
  max_frequency: 2.5         # Hz; assumed: above what the limiter's top speed needs at the full stride
  frequency_rate: 1.0        # Hz/s; assumed: a full-range change takes a couple of seconds
  linear_acceleration: 1.0   # m/s²; assumed: 0 to 0.5 m/s in half a second, a tenth of g
  angular_acceleration: 2.0  # rad/s²; assumed: comparable tip accelerations at the feet
  linear_jerk: 10.0          # m/s³; assumed: the acceleration limit reached in 0.1 s (a tenth of a 1 Hz step)
  angular_jerk: 20.0         # rad/s³; assumed: likewise 0.1 s to the angular acceleration limit
  transition_cycles: 1.0     # step cycles a gait change blends over; assumed
  stride_margin: 0.8         # share; assumed: leaves a fifth of the workspace for swing overshoot
  # share of a joint's envelope (the actuator's speed at the joint's angle)
  # the limiter lets a planned step ask for: the rest is for the body's sway
  # and the tracking error. measured (development seeds 1-3, closed loop,
  # scenarios/fast_walk.yaml at 1.0 and 1.4 m/s, realistic plant): at 1.0
  # the 1.4 m/s command walked 1.11-1.13 m/s with joint peaks up to 1.11 of
  # the envelope; at 0.95 it walked 1.06-1.08 m/s, peaks at most 1.023; the
  # 1.0 m/s command walked 1.00-1.01 m/s at both, peaks at most 1.015.
  speed_margin: 0.95         # share; measured: see above
  # stance_height: 0.39      # optional, m; absent: the robot description's stance.height

perception:                    # closed_loop only: the lidar's height scans (plant height_scan) in an elevation map
  enabled: false               # assumed: off until measured (docs/design/climbing.md); off, the closed loop is blind
  resolution: 0.04             # m; assumed: a foot's width (foot_radius 0.025), finer than the scan's spacing
  # A map height this close to the ground a leg last found is that ground
  # seen through the scan's noise: the blind plan stands. measured
  # (development seeds 1-2, flat_tripod): planning on the noisy map there
  # raised the cost of transport by a tenth and more.
  min_step: 0.03               # m; assumed: the scan's range noise (plant height_scan.range_noise)
  # Footholds off edges: one with ground edge_margin from its centre (along
  # the swing's way and across it) more than edge_step from its own is moved
  # along the way, short of it first, by up to edge_shift_max.
  edge_margin: 0.06            # m; assumed: the foot's radius (0.025) and a cell and a bit for the map's placement
  edge_step: 0.06              # m; assumed: twice the scan's range noise, under the 8 cm step of the scenarios
  edge_shift_max: 0.08         # m; assumed: half the stride at the climbing speed (0.3 m/s, 1 Hz)

terrain_adaptation:            # closed_loop only: swings that meet the ground early or late
  reach_depth: 0.10            # m; assumed: the 10 cm rocks of rough ground, within the leg's reach
  reach_speed: 0.5             # m/s; assumed: about the swing's own descent speed
  touchdown_speed: 0.3         # m/s; assumed, then measured on course seeds 1-5 (design note)
  contact_dwell: 0.01          # s; assumed: the touchdown curve's start shakes the force estimate for a tick or two
  late_after: 0.035            # s; assumed: the detector's touchdown p95 target (25 ms) plus the dwell
  posture_speed: 0.05          # m/s; assumed: 2 cm taken up over a 0.5 s stance
  walk_plane_share: 1.0        # of the slope; assumed: the body parallel to its feet's plane
  walk_plane_max_tilt: 0.35    # rad; assumed: 20°, the steepest ramp of the scenarios
  walk_plane_time: 1.5         # s; assumed: a slope lasts metres, a rock one foothold (design note)
  # The swing's apex from the steps found between the feet's grounds
  # (docs/design/climbing.md): swing_height on even ground, the step plus
  # step_clearance above it, at most swing_height_max.
  step_clearance: 0.05         # m; assumed: half a flat swing's clearance over the highest step found
  swing_height_max: 0.15       # m; measured: the highest apex every leg reaches over its nominal foothold at the stance height is 0.155-0.16 (the load check)
  step_memory: 4.0             # s; assumed: a flight of stairs is forgotten over a few strides past its top
  # The stumble reflex: a swing whose foot falls behind its command along its
  # way before its touchdown curve is raised and retried from where it is.
  # measured (development seeds 1-3, stairs_10cm): free swings trail by at
  # most 4.8 cm, blocked ones by 3.8 cm and more, growing while blocked (docs/design/climbing.md).
  stumble_lag: 0.045           # m; measured: above the 4.0 cm free swings trail by at 1.0 m/s (fast_walk, seeds 1-2)
  stumble_dwell: 0.01          # s; assumed: as contact_dwell
  stumble_raise: 0.05          # m; assumed: one retry takes a flat swing to swing_height_max

tip_controller:
  impedance:                 # task frame = body frame axes x, y, z
    kp: [1000, 1000, 1000]   # N/m; assumed: under the series spring's bound at every joint (test_gain_bound; design note)
    kv: [20, 20, 20]         # N·s/m; assumed: damping on 2.5 ms-late filtered velocity (design note)
  inverse_dynamics: true     # paper: feed-forward ID torques
  stance_forces: true        # paper: stance force solver feed-forward
  load_transition: 0.0       # share of stance; paper-faithful: a foot's load switches at touchdown and liftoff
  payload: 0.0               # kg carried by the body on top of the robot's mass; assumed: none
  solver:
    damping: 1.0e-4          # assumed: small enough that 3+ feet meet the wrench to 1e-3
    tolerance: 1.0e-3        # N and N·m; assumed
    friction: 0.8            # assumed: rubber feet on concrete or rock

contact_detector:              # touchdown and liftoff from the measured SEA torques (no foot sensors)
  torque_filter: 80.0          # Hz; assumed: passes a touchdown's load rise, keeps encoder noise out
  joint_coulomb: 1.0           # N·m; assumed: the realistic plant's nominal joint friction
  joint_viscous: 0.1           # N·m·s/rad; assumed: likewise
  friction_speed: 0.05         # rad/s; assumed: the filtered 14-bit velocity's noise
  touchdown_force: 20.0        # N; assumed: above the 99th percentile on a foot in the air (design note)
  liftoff_force: 14.0          # N; assumed: below it a foot unloading at the end of its stance slips
  phase_prior: 0.8             # assumed: the gait schedule is right four times in five

state_estimator:               # body position and velocity from the IMU and the feet in contact (linear KF)
  acceleration_noise: 0.5      # m/s²/√Hz; assumed: what the filter leaves out, beside the sensor's 0.02
  foot_drift: 0.01             # m/√s; assumed: a standing foot slips a few millimetres per step at most
  foot_position_noise: 0.005   # m; assumed: encoders, the links' compliance and the rolling foot
  foot_velocity_noise: 0.05    # m/s; assumed: filtered encoder differences at the foot's lever
  settle_time: 0.02            # s; assumed: a foot's load rises and it sinks in after touchdown
  innovation_gate: 16.3        # source: the chi-square 99.9 % point for 3 degrees of freedom
  slip_ratio: 0.5              # horizontal / vertical force; measured: flat walking p99 0.36, feet sliding behind a caught foot median 0.31-0.44, p90 0.60-0.66 (docs/design/state-estimation.md)
  still_joint_speed: 0.02      # rad/s; assumed: above a settling body's joints, far above a gyro bias's turn
  still_averaging: 0.1         # s; assumed: a tenth of a second smooths the 14-bit velocity steps
  # heading_noise and yaw_bias_drift were checked for the datasheet IMU on
  # development seeds 1-5 (scenarios/campaigns/tune_estimator_heading.yaml,
  # flat, rough and the course, a 3 x 3 grid): no pair within the gyro's
  # physical figures did clearly better; every run's yaw drift stayed at
  # most 0.085 deg/m (0.061 with these). The pair that did best on medians,
  # heading_noise 3.0e-5, trusts the gyro below its own datasheet noise
  # (8.7e-5 rad/√s, config/plants/realistic.yaml): not taken.
  # These three size the heading's uncertainty where the feet may turn it
  # (feet_correct_heading: true); with the shipped false the linear KF's feet
  # leave the heading out and none of them changes its estimate.
  heading_noise: 1.0e-4        # rad/√s; source: about the datasheet gyro's angle random walk, 8.7e-5 rad/√s
  yaw_bias_prior: 2.0e-4       # rad/s; assumed: what a second of standing still leaves (design note)
  yaw_bias_drift: 1.0e-5       # rad/s/√s; assumed: about twice the datasheet bias instability's random walk (3.9e-5 rad/s over 100 s)
  # Whether the stance feet may turn the heading and the vertical gyro bias.
  # false: the gyro carries the heading (its bias measured standing still);
  # the feet's position and velocity corrections leave it alone. Measured on
  # development seeds 1-4 of the 200 m soak (docs/design/state-estimation.md):
  # on flat ground the feet's yaw read turned the estimate at 2-4e-4 rad/s
  # while walking, more than the datasheet gyro's bias wander.
  feet_correct_heading: false
  filter: linear_kf            # linear_kf or invariant_ekf (docs/design/state-estimation.md)
  invariant_ekf:
    accel_noise: 0.1           # m/s²/√Hz; assumed: the sensor's noise and the held sample's miss, ×3 (design note)
    # gyro_noise and gyro_bias_drift were checked for the datasheet IMU on
    # development seeds 1-5 (scenarios/campaigns/tune_invariant_ekf.yaml, a
    # 3 x 3 grid): the yaw drift hardly moves with either (every run at most
    # 0.042-0.049 deg/m across the grid, 0.048 with these); kept.
    gyro_noise: 1.0e-3         # rad/s/√Hz; assumed: ten times the sensor's, the held sample's miss
    still_gyro_noise: 1.0e-3   # rad/s; assumed: a GX5-class gyro's white noise in one 100 Hz sample
    gyro_bias_prior: 1.0e-3    # rad/s; assumed: a MEMS gyro's turn-on bias, each axis
    gyro_bias_drift: 1.0e-5    # rad/s/√s; assumed: as yaw_bias_drift
    accel_bias_prior: 0.05     # m/s²; assumed: a MEMS accelerometer's turn-on bias
    accel_bias_drift: 1.0e-4   # m/s²/√s; assumed: its instability, ~1e-3 m/s² over minutes
    tilt_prior: 0.01           # rad; assumed: an AHRS at rest holds roll and pitch to a few milliradians

body_feedback:                 # closed_loop only: a body wrench from the state estimate (virtual model control)
  height_stiffness: 2000.0     # N/m; assumed: 50.5 kg rides at about 1 Hz
  height_damping: 300.0        # N·s/m; assumed: damping ratio near 0.5
  velocity_gain: 300.0         # N·s/m; assumed: a 1 m/s speed error asks for a sixth of g
  attitude_stiffness: 300.0    # N·m/rad; assumed: about 1.4 Hz in roll against ~4 kg·m²
  attitude_damping: 30.0       # N·m·s/rad; assumed: damping ratio near 0.4
  yaw_rate_gain: 30.0          # N·m·s/rad; assumed: as the attitude damping, about the vertical

track_hold:                    # closed_loop only: the heading and the line the command walks, against the estimate
  heading_gain: 1.0            # 1/s; assumed: a heading error halves in 0.7 s, under a 1 Hz step
  max_yaw_rate: 0.2            # rad/s; assumed: a fifth of a tripod's turning rate
  cross_track_gain: 0.5        # 1/s; assumed: half as fast as the heading
  max_lateral_speed: 0.1       # m/s; assumed: a fifth of the walking speed
  update_interval: 0.1         # s; assumed: ten small steps a second, inside the ramp's jerk time

path_follower:                 # a scenario's path (or leggo serve's) turned into twists, against the estimate
  lookahead: 1.0               # m; assumed: two strides of the tripod at 0.5 m/s and 1 Hz
  max_lateral_acceleration: 0.3  # m/s²; assumed: a thirtieth of g, far inside the support polygon's margin
  max_yaw_rate: 0.5            # rad/s; assumed: half a tripod's turning rate (track_hold: 0.2 is a fifth)
  heading_gain: 1.0            # 1/s; assumed: as track_hold's
  goal_deceleration: 0.25      # m/s²; assumed: a quarter of the twist ramp's acceleration
  heading_tolerance: 0.05      # rad; assumed: 3 deg, finer than a goal pose from a 2 Hz SLAM needs
  update_interval: 0.1         # s; assumed: as track_hold's (the ramp replans on every new twist)

localization:                  # pose corrections from outside (a SLAM's), fused into a map -> odom transform (REP 105)
  enabled: false               # assumed: off unless a SLAM feeds it (the scenario's plant slam, or leggo serve's slam/pose)
  max_latency: 0.3             # s; assumed: a lidar SLAM's scan matching, delivered within 300 ms
  max_future: 0.05             # s; assumed: the clock offset between two hosts synchronised by NTP or PTP
  max_jump: 2.0                # m; assumed: about ten times the drift the odometry builds over 30 m walked (position_drift)
  # The odometry's drift against the map grows with the motion, not the time
  # (docs/design/paths.md, "Drift"): standing, only the gyro's bias wanders.
  position_drift: 0.03         # m/√m walked; assumed: 0.16 m over 30 m, half a percent
  yaw_drift: 0.003             # rad/√m walked; assumed: 0.9 deg over 30 m, 0.03 deg/m
  turn_drift: 0.01             # rad/√rad turned; assumed: 0.8 deg over a 120 deg bend (feet slip as they turn)
  gyro_drift: 4.0e-5           # rad/√s; assumed: the datasheet gyro's bias instability (8 deg/h) as a heading random walk

leg_health:                    # leg failure detection from the joint encoders and SEA torques (both modes)
  torque_residual: 5.0         # N·m; assumed: above the coxa's and tibia's swing torques (~2 N·m)
  torque_residual_share: 0.3   # of the expected torque; assumed: the two-mass drive's overshoot and rise
  torque_persist: 0.1          # s; assumed: twice the longest healthy excursion measured (design note)
  latency_ticks: 2             # ticks; assumed: one tick of actuation and one of sensing latency
  steady_residual: 2.0         # N·m; assumed: ten times the torque sensor's noise (0.2 N·m)
  steady_residual_share: 0.05  # of the expected torque; assumed: the drive's steady tracking error
  steady_rate: 300.0           # N·m/s; assumed: above a stance's load ramp, below a touchdown's step
  steady_window: 0.02          # s; assumed: 16 ticks, longer than the sensor noise's correlation
  steady_persist: 0.05         # s; assumed: twice the longest healthy excursion measured (design note)
  steady_speed_share: 0.5      # of the joint's rated speed (its envelope at mid-range); measured: a fast healthy tibia reads no torque
  saturation_hold: 0.1         # s; assumed: half a period of the drive's rotor-spring resonance
  rate_factor: 3.0             # of the joint's envelope at its fastest; assumed: no drive reaches three times it
  rate_events: 3               # steps; assumed: one glitch is noise, three in rate_window are a fault
  rate_window: 0.1             # s; assumed
  range_margin: 0.1            # rad beyond the joint limits; assumed: the hard stops give ~0.05 rad
  frozen_travel: 0.15          # rad; measured: 0.05 fired on healthy tibias lagging a liftoff
  imu_timeout: 0.05            # s; assumed: five missed samples of the 100 Hz IMU
  react: true                  # closed_loop: park the first failed leg, walk the five-leg wave
  park_lift: 0.15              # m; measured: 0.10 left a broken tibia 2 cm off the ground
  park_time: 0.5               # s; assumed: about a swing's duration at 1 Hz
  park_body_shift: 0.5         # share; assumed: half the way to the five feet's centre, inside reach

runtime:                     # leggo serve: the robot state machine and the cmd_vel guard
  transition_time: 3.0       # s to stand up or sit down; assumed: slow enough to stay quasi-static
  sit_height: 0.25           # m; assumed: the femur limit allows no lower at the footholds
  estop_damping: 5.0         # N·m·s/rad; assumed: lowers a 50 kg body gently, no chatter at 800 Hz
  max_tilt: 0.7              # rad; assumed: as the simulator's fall tilt, past recovery for a hexapod
  joint_margin: 0.15         # rad beyond a joint's range; assumed: encoder error plus overshoot
  max_linear_speed: 1.5      # m/s; assumed: just above the 1.45 m/s kinematic top speed
  max_yaw_rate: 1.5          # rad/s; assumed: comparable tip speeds to the linear limit
  command_timeout: 0.5       # s; assumed: ten missed messages of 20 Hz teleop
  takeover_after: 0.5        # s; assumed: as the timeout: an operator silent that long has let go
  driver_timeout_periods: 2  # periods (serve --plant shm); assumed: tolerates one late frame of an 800 Hz bus
  path_speed: 0.5            # m/s along rt/goal_pose and rt/plan; assumed: the paper's headline speed
  goal_tolerance: 0.2        # m; assumed: a body half-width, as the shipped path scenarios
