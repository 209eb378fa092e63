# The realistic plant: what the real Bruce's drives, bus and mechanics add to
# the paper's equations, each number from a public source or a stated
# assumption (README, "Plant profiles"; no P170 Orion datasheet is public).
# The default for every shipped scenario and the paper suite.
name: realistic

actuator:
  model: two_mass
  # source: UT-SEA v2 and Apptronik-class linear SEAs, 300-350 kN/m (Paine et
  # al., published model code); unverified for the P170 Orion.
  spring_stiffness: 350000  # N/m
  # assumed: a die spring has little damping of its own; a few per cent of
  # critical against the reflected mass.
  spring_damping: 500       # N·s/m
  # source: m = J_rotor (2 pi N / lead)^2 spans 60-360 kg for plausible rotors
  # and 2-3 mm leads; 300 kg is the UT/Apptronik figure (docs/results/plant_sensitivity.md).
  reflected_mass: 300       # kg
  # source: the published SEA force-loop form Kp = (w^2 m - k)/k,
  # Kd = 2 zeta w m / k, poles placed at 20-30 Hz (IHMC's public SEA model;
  # an SEA retrofit reached ~30 Hz).
  force_loop_frequency: 25  # Hz
  force_loop_damping: 0.7   # source: as above
  # assumed: the Axon drive closes its force loop locally at 8x the 800 Hz bus
  # rate (published SEA drives run 1-10 kHz).
  drive_rate: 6400          # Hz
  # assumed: a ball screw of ~90 % efficiency loses ~1 % of peak force to
  # Coulomb friction and ~60 N at top speed to viscous losses.
  nut_coulomb_friction: 30  # N
  nut_viscous_friction: 200 # N·s/m

latency:
  # assumed: one 800 Hz EtherCAT cycle each way (read, then write on the next
  # frame), 2.5 ms round trip.
  sensing_ticks: 1          # ticks
  actuation_ticks: 1        # ticks

imu:
  rate: 100                 # Hz; source: paper Table I (Microstrain GX5, 100 Hz)
  # What the unit outputs (include/leggo/sim/imu_model.hpp). The figures are
  # the MicroStrain 3DM-GX5-25 datasheet's typical values, converted to SI;
  # they were transcribed without the document at hand in this repository:
  # check them against it before quoting them (docs/design/plant.md).
  model: datasheet
  latency: 0.001            # s; assumed: a millisecond from the unit's sample to the controller's read
  misalignment: 8.7e-4      # rad; source: datasheet, alignment error ±0.05°
  # assumed: the unit's complementary filter follows gravity over about a
  # second; its walking tilt error is measured in docs/design/plant.md.
  attitude_time_constant: 1.0  # s
  gyro:
    noise_density: 8.7e-5   # rad/s/√Hz; source: datasheet, 0.005 °/s/√Hz
    bias_instability: 3.9e-5  # rad/s; source: datasheet, 8 °/h
    bias_correlation_time: 100  # s; assumed: the datasheet gives no time; a MEMS gyro's Allan plateau lies near 100 s
    turn_on_bias: 7.0e-4    # rad/s; source: datasheet, initial bias error ±0.04 °/s
    scale_error: 5.0e-4     # fraction; source: datasheet, scale factor stability ±0.05 %
    range: 5.24             # rad/s; source: datasheet, ±300 °/s
  accel:
    noise_density: 2.5e-4   # m/s²/√Hz; source: datasheet, 25 µg/√Hz
    bias_instability: 3.9e-4  # m/s²; source: datasheet, 0.04 mg
    bias_correlation_time: 100  # s; assumed: as the gyro's
    turn_on_bias: 0.0196    # m/s²; source: datasheet, initial bias error ±0.002 g
    scale_error: 3.0e-4     # fraction; source: datasheet, scale factor stability ±0.03 %
    range: 78.5             # m/s²; source: datasheet, ±8 g

# The SLAM payload (paper, "Sensor Payload": lidar + IMU with an EKF pose
# filter; its output gave the paper's body-height and velocity figures).
# No figure of it is published: every number here is assumed, and the
# body height measured through it (metrics.json's body_height_p2p_slam_m)
# depends on position_noise (docs/design/plant.md).
slam:
  rate: 100                 # Hz; assumed: the pose filter's output at its IMU's rate
  latency: 0.05             # s; assumed: a lidar scan's processing
  position_noise: 0.002     # m; assumed: a lidar-inertial pose filter's jitter, a few millimetres
  yaw_noise: 0.002          # rad; assumed: likewise, a tenth of a degree
  drift: 0.001              # m/√s; assumed: a map that wanders centimetres over minutes
  yaw_drift: 1.0e-4         # rad/√s; assumed: likewise, a fraction of a degree over minutes
  dropout_rate: 0.01        # 1/s; assumed: a lost scan match every couple of minutes
  dropout_duration: 0.5     # s; assumed

# The lidar's scan of the ground (the SLAM payload's lidar, paper "Sensor
# Payload"): a grid of rays onto the ground around the robot, for the
# closed loop's elevation map (controller perception). Range figures are a
# Velodyne VLP-16's, the class of lidar such payloads carry.
height_scan:
  rate: 10                  # Hz; source: VLP-16 datasheet, 5-20 Hz rotation, 10 Hz its default
  latency: 0.05             # s; assumed: a scan's transfer and the driver's point-cloud processing
  rows: 16                  # rays along the body's x; assumed: the ground ahead every 6 cm
  columns: 24               # rays across; assumed: every 6 cm across the feet's width
  # The body hides the ground under and beside it from a lidar on its front:
  # the grid looks ahead, and the map remembers what the feet walk onto.
  near: 0.6                 # m ahead of the body's origin; assumed: just past the body's front
  far: 1.5                  # m; assumed: a couple of strides ahead of the front feet
  half_width: 0.7           # m; assumed: beyond the feet's lateral reach
  mount: [0.55, 0.0, 0.45]  # m, body frame; assumed: the payload on a bracket at the body's top front edge
  range_noise: 0.03         # m; source: VLP-16 datasheet, range accuracy ±3 cm typical
  dropout: 0.05             # share of rays; assumed: dark or glancing returns
  max_range: 5.0            # m; source: well within the VLP-16's 100 m

encoder:
  bits: 14                  # bits per turn; assumed: a 14-bit absolute joint encoder
  # assumed: drives report velocity as filtered encoder differences; 100 Hz
  # keeps the 14-bit step's 0.3 rad/s per tick noise out of the damping term.
  velocity_filter: 100      # Hz

joint_friction:
  coulomb: 1.0              # N·m; assumed: printed-link bearings and rod ends, ~1 % of peak torque
  viscous: 0.1              # N·m·s/rad; assumed: as the ideal plant

physics:
  # assumed: two MuJoCo steps per 800 Hz tick, with Euler integration; a
  # Bruce-like model with leg-leg collisions ran stably at this rate.
  rate: 1600                   # Hz
  # assumed: firm ground in MuJoCo's soft contact; at least two physics steps
  # (MuJoCo's rule for a stable contact), a few milliseconds for hard ground.
  ground_time_constant: 0.004  # s
  # MuJoCo's soft friction lets a foot creep under a steady sideways load
  # that rubber on concrete holds well below its friction limit. measured
  # (side_slope_10deg, development seed 2, perfect IMU): the six stance feet
  # crept downhill 21 mm per stance together at MuJoCo's default 1, 8 at 3,
  # 2.7 at 10, 0.7 at 30; the walk left its line 0.68, 0.38, 0.23, 0.20 m.
  ground_impratio: 10          # friction-to-normal impedance ratio; measured: see above


drive_watchdog:             # leggo sim-driver: what the drives do when the controller falls silent
  # assumed: eight 800 Hz periods without a command (10 ms) is a dead
  # controller, not jitter; a real drive's EtherCAT watchdog is set alike.
  command_timeout: 0.01     # s
  # assumed: as the controller's own e-stop damping (config/controller.yaml,
  # runtime.estop_damping): lowers the body gently, no chatter.
  damping: 5.0              # N·m·s/rad

model_error:                # each seed draws the plant within these (uniform)
  body_mass: 0.05           # fraction; assumed: a 2.5 kg unknown in cabling, battery and fasteners
  com: 0.02                 # m; assumed: battery and payload placement, per horizontal axis
  com_height: 0.01          # m; assumed: as above, vertically
  link_mass: 0.10           # fraction; assumed: printed parts and actuator rods
  inertia: 0.20             # fraction; assumed: the box and rod inertias are rough shapes
  spring: 0.15              # fraction; assumed: spring and preload tolerance, 300-350 kN/m and beyond
  joint_friction: 0.5       # fraction; assumed: bearing preload and wear vary joint to joint
  # assumed: rubber on concrete, rock and dirt varies by a quarter either
  # way around what the scenario says its ground is (terrain.friction, the
  # draws' mean): the shipped scenarios' 0.8 gives 0.6 to 1.0.
  ground_friction: 0.25     # fraction
