# Controller parameters. Every key is required unless marked optional.

# paper: the paper's open-loop controller, exactly; closed_loop: it plus the
# body feedback, track hold, step-frequency raising and terrain adaptation
# below, on the state estimate (README, "The closed loop"). A scenario's
# `mode` key, or --mode on run, serve and view, overrides it.
mode: closed_loop            # the default since the closed loop landed; the paper suite runs both

control_rate: "800"            # Hz, paper: the control stack runs at 800 Hz

locomotion:
  swing_height: 0.1          # m; assumed: a tenth of a metre clears rubble on flat runs
  step_frequency: 1.0        # Hz, paper: tripod at 1 Hz
  min_frequency: 0.25        # Hz
  max_frequency: 2.5         # Hz; assumed: above the 1.77 Hz the kinematic top speed needs
  frequency_rate: 1.0        # Hz/s; assumed: a full-range change takes a couple of seconds
  linear_acceleration: 1e-320   # m/s²; assumed: 0 to 0.5 m/s in half a second, a tenth of g
  angular_acceleration: 2.0  # rad/s²; assumed: comparable tip accelerations at the feet
  linear_jerk: 10.0          # m/s³; assumed: the acceleration limit reached in 0.1 s (a tenth of a 1 Hz step)
  angular_jerk: 20.0         # rad/s³; assumed: likewise 0.1 s to the angular acceleration limit
  transition_cycles: 1.0     # step cycles a gait change blends over
  stride_margin: 0.8         # assumed: leaves a fifth of the workspace for swing overshoot
  speed_margin: 0.8          # assumed: leaves a fifth of the joint speed for the swing's shape
  # stance_height: 0.39      # optional, m; absent: the robot description's stance.height

perception:
  enabled: false
  resolution: 0.04             # m
  min_step: 0.03               # m
  edge_margin: 0.06            # m
  edge_step: 0.06              # m
  edge_shift_max: 0.08         # m

terrain_adaptation:            # closed_loop only: swings that meet the ground early or late
  # assumed: the 10 cm rocks of rough ground; a foot 10 cm lower than planned
  # is still inside the leg's vertical reach at Bruce's stance height.
  reach_depth: 0.10            # m
  # assumed: about the swing's own descent speed (10 cm in a fifth of a 1 Hz step).
  reach_speed: 0.5             # m/s
  # A swing meets its foothold still moving down at this speed (one that
  # finds no ground there lands and then reaches, late_after below): the
  # touchdown curve would otherwise end at rest, its last 2 mm taking
  # 30 ms, and a foot aimed a few millimetres into soft ground (a stance
  # foot's loaded depth; grass) met it early and hovered on it at 6-17 N,
  # inside the force estimate's noise, until its stance loaded it (the
  # course's grass, seeds 1-5: touchdown p95 30-46 ms there). assumed:
  # under the swing's own descent (0.5 m/s above); measured, the course at
  # 0.3 m/s, seeds 1-5: 0.2 m/s gave a touchdown p95 of 15-24 ms, 0.3 gave
  # 11-15, 0.4 gave 7.5-10 but a missed touchdown on flat seed 5 (README,
  # "The closed loop").
  touchdown_speed: 0.3         # m/s
  # assumed: the start of the touchdown curve shakes the force estimate past
  # the touchdown force for a tick or two (measured: flat seed 4, true force
  # zero); a foot on the ground stays there. At the swing's descent speed
  # 10 ms is 3 mm further down.
  contact_dwell: 0.01          # s
  # assumed: the detector confirms a touchdown within 25 ms (its p95, README
  # "Contact detection") plus the dwell; later than that there is no ground.
  late_after: 0.035            # s
  # assumed: a 2 cm height difference taken up over a 0.5 s stance, slow
  # beside the legs' impedance loop.
  posture_speed: 0.05          # m/s
  # The walk plane: the least-squares plane through the ground each foot last
  # found. The body poses to this share of its slope (its z along the
  # plane's normal, footholds following), so on a ramp the legs stand as on
  # level ground instead of the downhill ones reaching down and the uphill
  # ones folding. assumed: the whole slope, the body parallel to its feet's plane.
  walk_plane_share: 1.0        # of the slope
  # assumed: 20°, the steepest ramp of the scenarios; beyond it the
  # downhill shift of the centre of mass over the feet (0.39 m × sin 20° =
  # 13 cm) eats too much of a tripod's support.
  walk_plane_max_tilt: 0.35    # rad
  # assumed: a slope lasts metres, a rock one foothold: 1.5 s (0.45 m at
  # 0.3 m/s, three steps at 1 Hz) poses the body to a 3 m ramp while every
  # foot is on it, and averages a rock under one foot over the touchdowns
  # after it. Measured (rocks_10cm, seeds 1-10): 0.5 s tilted the body to
  # each rock's plane and held the track worse (cross-track 0.23 m mean,
  # 0.37 worst against 0.17 and 0.30; README, "The closed loop").
  walk_plane_time: 1.5         # s
  step_clearance: 0.05         # m
  swing_height_max: 0.15       # m
  step_memory: 4.0             # s
  stumble_lag: 0.045           # m
  stumble_dwell: 0.01          # s
  stumble_raise: 0.05          # m

tip_controller:
  impedance:                 # task frame = body frame axes x, y, z
    # The series spring bounds the impedance (README, "Choosing the gains"):
    # a commanded joint stiffness Kp·l² (l the joint-to-foot lever) above the
    # spring's k·r² is not passive once the SEA's dynamics and the bus delay
    # are there. Tightest at the tibia: l = 0.365 m against k·r² = 350 kN/m ×
    # (25 mm)² = 219 N·m/rad, so Kp < 1640 N/m; 1000 N/m keeps a 40 % margin
    # (133 N·m/rad). Measured on the realistic plant (flat_tripod, seed 1):
    # Kp 1500 walks at 0.27-0.51 m/s with 90-115 mm height swings, 2000 worse.
    kp: [1000, 1000, 1000]   # N/m; assumed: from the passivity bound above
    # Damping acts on velocity from filtered encoder differences, 2.5 ms late:
    # Kv 50 already gives 60-90 mm height swings (measured as above), 20 gives 10-15 mm.
    kv: [20, 20, 20]         # N·s/m; assumed: see above
  inverse_dynamics: true     # paper: feed-forward ID torques
  stance_forces: true        # paper: stance force solver feed-forward
  load_transition: 0.0       # paper-faithful: a foot's load switches at touchdown and liftoff
  payload: 0.0               # kg carried by the body on top of the robot's mass
  solver:
    damping: 1.0e-4          # assumed: small enough that 3+ feet meet the wrench to 1e-3
    tolerance: 1.0e-3        # N and N·m
    friction: 0.8            # assumed: rubber feet on concrete or rock

contact_detector:              # touchdown and liftoff from the measured SEA torques (no foot sensors)
  # assumed: 80 Hz passes a touchdown's load rise (a few ms) and keeps the
  # 14-bit encoders' velocity-difference noise out of the force estimate
  # (tuned on flat seeds 2 and 5, the course's seed 3 and rough seed 2; README).
  torque_filter: 80.0          # Hz
  # The joints' friction, which the drives' torque overcomes before any of
  # it reaches the ground: left out, it showed as a ±5-9 N normal force on a
  # foot in the air, switching sign with the joints' motion (flat seed 2:
  # regressed on the joint speeds, 9 N standard deviation at a 20 Hz filter,
  # 2 N left). assumed: what a bench test of the joints would give, the
  # realistic plant's nominal (config/plants/realistic.yaml draws each
  # joint within ±50 % of it).
  joint_coulomb: 1.0           # N·m
  joint_viscous: 0.1           # N·m·s/rad
  # assumed: the 100 Hz-filtered 14-bit velocity's noise, a few hundredths
  # of rad/s; slower than that the motion's sign is not known.
  friction_speed: 0.05         # rad/s
  # With the friction taken off, the estimate on a foot in the air is
  # 7.7 N standard deviation, 99th percentile 18.5 N (flat seeds 2 and 4;
  # 11 N and 25 N without). assumed: contact above that 99th percentile, an
  # eighth of a tripod foot's share of Bruce's weight (50.5 kg × g / 3 =
  # 165 N). Gone below 14 N, as before the friction was modelled: a foot
  # unloading at the end of its stance rolls and slips, and 10 N kept such
  # feet in the state estimate longer (rocks_10cm seeds 1-5: yaw drift up to
  # 0.09 against 0.05 deg/m, cross-track 0.23 m mean against 0.21).
  touchdown_force: 20.0        # N
  liftoff_force: 14.0          # N
  phase_prior: 0.8             # assumed: the gait schedule is right four times in five

state_estimator:               # body position and velocity from the IMU and the feet in contact (linear KF)
  # assumed: the accelerometer's own noise (0.02 m/s² at 100 Hz) is small
  # beside what the filter leaves out: the 100 Hz sample held over eight
  # ticks, the IMU's offset from the body origin, vibration at touchdown.
  acceleration_noise: 0.5      # m/s²/√Hz
  # assumed: a standing foot slips a few millimetres per step at most.
  foot_drift: 0.01             # m/√s
  # assumed: the 14-bit encoders put a foot within 0.3 mm; the links' and
  # feet's compliance and the rolling foot add a few millimetres.
  foot_position_noise: 0.005   # m
  # assumed: 100 Hz-filtered encoder differences (0.3 rad/s steps raw) give
  # a few hundredths of a metre per second at the foot's lever.
  foot_velocity_noise: 0.05    # m/s
  # assumed: a foot's load rises and it sinks into the ground over the first
  # couple of hundredths of a second after the detector's touchdown.
  settle_time: 0.02            # s
  # source: the chi-square 99.9 % point for 3 degrees of freedom; beyond it
  # an innovation is a slip or a bounce, not noise.
  innovation_gate: 16.3
  slip_ratio: 0.5
  # assumed: a 14-bit encoder's velocity jumps by 0.3 rad/s a count, so the
  # joint speeds are averaged over a tenth of a second first; a body settling
  # after standing up moves its joints at about 0.01 rad/s (measured, flat
  # seed 1), and turning at a gyro bias (1e-3 rad/s) far slower, so the mean
  # gyro reading while every averaged speed is below this is the bias.
  still_joint_speed: 0.02      # rad/s
  still_averaging: 0.1         # s
  # The heading and what is left of the vertical gyro bias are filter states
  # too: a foot standing still turns in the body frame as the body turns, so
  # the stance feet measure the yaw rate the gyro reads with its bias.
  # assumed: the AHRS integrates 1e-3 rad/s of gyro noise at 100 Hz, 1e-4 rad/√s.
  heading_noise: 1.0e-4        # rad/√s
  # assumed: a second of standing still (20-30 still samples of the gyro's
  # 1e-3 rad/s noise, counted on rough seeds 3 and 5) leaves the bias known
  # to about 2e-4 rad/s; b starts from that spread, and again at every still
  # sample. (5e-4 let rocks' slips pull b off by as much: rough seed 5.)
  yaw_bias_prior: 2.0e-4       # rad/s
  # assumed: a bias instability of ~1e-4 rad/s over minutes.
  yaw_bias_drift: 1.0e-5       # rad/s/√s
  feet_correct_heading: false
  # Which filter estimates the body: linear_kf (the keys above; roll and
  # pitch the IMU's) or invariant_ekf (below: the attitude its own, from
  # the gyro, gravity and the feet; it shares the keys above but
  # acceleration_noise, heading_noise and yaw_bias_*). README, "State estimation".
  filter: linear_kf
  invariant_ekf:
    # assumed: the accelerometer's own noise (2e-3 m/s²/√Hz) and what the
    # held 100 Hz sample misses of a walk's body acceleration (~0.3 m/s²
    # changing within 10 ms: 0.3 × √0.01 s = 0.03 m/s²/√Hz), with a margin of
    # three. It sets how hard gravity holds the filter's roll and pitch: at
    # the linear KF's 0.5 a tilt error lasted minutes and stairs the height
    # (measured: vertical drift -0.10 to -0.14 m in 20 m, flat seeds 1-2, paper mode).
    accel_noise: 0.1           # m/s²/√Hz
    # assumed: the gyro's own noise is 1e-4 rad/s/√Hz (1e-3 rad/s at
    # 100 Hz); the sample held over eight ticks while the body's rate
    # changes (a few hundredths of rad/s within 10 ms at a touchdown) is
    # ten times that.
    gyro_noise: 1.0e-3         # rad/s/√Hz
    # assumed: a GX5-class gyro's white noise in one 100 Hz sample.
    still_gyro_noise: 1.0e-3   # rad/s
    # assumed: a MEMS gyro's turn-on bias, about 1e-3 rad/s (0.06 °/s) each axis.
    gyro_bias_prior: 1.0e-3    # rad/s
    # assumed: as yaw_bias_drift, a bias instability of ~1e-4 rad/s over minutes.
    gyro_bias_drift: 1.0e-5    # rad/s/√s
    # assumed: a MEMS accelerometer's turn-on bias, a few hundredths of m/s².
    accel_bias_prior: 0.05     # m/s²
    # assumed: its instability, ~1e-3 m/s² over minutes.
    accel_bias_drift: 1.0e-4   # m/s²/√s
    # assumed: an AHRS at rest holds roll and pitch to a few milliradians.
    tilt_prior: 0.01           # rad

body_feedback:                 # closed_loop only: a body wrench from the state estimate (virtual model control)
  # assumed: 50.5 kg on 2 kN/m and 300 N·s/m rides at about 1 Hz with a
  # damping ratio near 0.5 — slower than the legs' own impedance loop.
  height_stiffness: 2000.0     # N/m
  height_damping: 300.0        # N·s/m
  # assumed: a 1 m/s speed error asks for 6 m/s² (a sixth of g) of the body.
  velocity_gain: 300.0         # N·s/m
  # assumed: about 1.4 Hz in roll against the robot's ~4 kg·m² (the body box
  # ~1.2, the legs the rest), damping ratio near 0.4; a 0.05 rad tilt asks
  # for 15 N·m of the stance feet.
  attitude_stiffness: 300.0    # N·m/rad
  attitude_damping: 30.0       # N·m·s/rad
  # assumed: as the attitude damping, about the vertical.
  yaw_rate_gain: 30.0          # N·m·s/rad

track_hold:                    # closed_loop only: the heading and the line the command walks, against the estimate
  # assumed: a heading error halves in 0.7 s, under a step at 1 Hz, so a
  # rock's kick is undone within a step or two; 0.2 rad/s is a fifth of the
  # yaw rate a tripod turns at and bounds what a bad estimate can do.
  heading_gain: 1.0            # 1/s
  max_yaw_rate: 0.2            # rad/s
  # assumed: half as fast as the heading (a sideways offset is mostly what a
  # heading error left behind); 0.1 m/s is a fifth of the walking speed.
  cross_track_gain: 0.5        # 1/s
  max_lateral_speed: 0.1       # m/s
  # assumed: ten updates a second, each a small step the twist ramp walks in
  # well under its 0.1 s jerk time (README, "Track hold").
  update_interval: 0         # s

leg_health:                    # leg failure detection from the joint encoders and SEA torques (both modes)
  # Torque tracking: the measured SEA torque against the command, delayed by
  # latency_ticks and lagged at the robot file's force bandwidth. On the
  # realistic plant a healthy drive's residual stays out of 5 N·m + 30 % for
  # at most 0.043 s (a stance's load stepping in; flat, rough, course).
  torque_residual: 5.0         # N·m; assumed: above the coxa's and tibia's swing torques (~2 N·m)
  torque_residual_share: 0.3   # of the expected torque; assumed: the two-mass drive's overshoot and rise
  torque_persist: 0.1          # s; assumed: twice the longest healthy excursion measured (0.043 s)
  latency_ticks: 0x2             # ticks; assumed: one tick of actuation and one of sensing latency
  # Steady tracking: while the expected torque changes by less than
  # steady_rate (no touchdown or liftoff step under way) the measured torque
  # must hold it far more tightly. A healthy drive stays out of 2 N·m + 5 %
  # for at most 0.026 s there (measured: realistic plant, rough terrain and
  # the course, seeds 1-5, 754 s); a 30 % actuator at its limit or an
  # unlinked tibia under a light stance load stays out for good.
  steady_residual: 2.0         # N·m; assumed: ten times the torque sensor's noise (0.2 N·m)
  steady_residual_share: 0.05  # of the expected torque; assumed: the drive's steady tracking error
  steady_rate: 300.0           # N·m/s; assumed: touchdowns and liftoffs step a femur's torque at thousands of N·m/s, a stance's load ramps at ~200
  steady_window: 0.02          # s; assumed: 16 ticks, longer than the sensor noise's correlation
  steady_persist: 0.05         # s; assumed: twice the longest healthy excursion measured (0.026 s)
  steady_speed_share: 0.5      # of the joint's rated top speed; measured: a healthy tibia swinging at 9 rad/s (1.1 m/s) read 0 N·m of a 4.5 N·m command
  # A command past the drive's limit opens its force loop: the spring's force
  # then follows the rotor's momentum (a touchdown reversing a femur left its
  # healthy drive at 88 N·m of its 103 N·m limit for 0.1 s, 1.4 m/s), so the
  # steady check rests while the command is past the limit and this long after.
  saturation_hold: 0.1         # s; assumed: half a period of the drive's rotor-spring resonance (5.4 Hz at 350 kN/m, 300 kg reflected)
  # Encoder plausibility: faster than the joint can move, outside its range,
  # or unchanged while the foot's commanded motion asks it to travel (a
  # frozen encoder, or a limp joint resting on its stop).
  rate_factor: 3.0             # of the joint's rated top speed; assumed: no drive reaches three times it
  rate_events: 3               # steps; assumed: one glitch is noise, three in rate_window are a fault
  rate_window: 0.1             # s
  range_margin: 0.1            # rad beyond the joint limits; assumed: the limits' hard stops give ~0.05 rad
  frozen_travel: 0.15          # rad; measured: 0.05 (130 counts) fired on healthy tibias lagging a liftoff (rough terrain)
  imu_timeout: 0.05            # s; assumed: five missed samples of the 100 Hz IMU
  # The reaction (closed_loop only): the first failed leg is lifted and held
  # off the ground, and the gait becomes the five-leg wave without it
  # (four feet always down; the stance forces spread over the five).
  react: true
  park_lift: 0.15              # m; measured: 0.10 left a broken tibia hanging 2 cm off the ground (flat, RL), 0.15 leaves 8 cm; reachable over the nominal foothold
  park_time: 0.5               # s; assumed: about a swing's duration at 1 Hz
  # The body moves this share of the way towards the centre of the five
  # remaining nominal footholds while the leg parks (for a corner leg of
  # Bruce the whole way is 0.13 m), away from the edge of the four-foot
  # supports that the five-leg wave walks on.
  park_body_shift: 0.5         # share; assumed: half the way, inside the legs' reach at the nominal footholds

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
  # leggo serve --plant shm: a driver whose newest joint state is older than
  # this many control periods has stopped (crashed, unplugged, hung); the robot
  # e-stops. assumed: two periods tolerates one late frame of an 800 Hz bus
  # (jitter), and detection then comes within three periods (3.75 ms).
  driver_timeout_periods: 2  # periods
