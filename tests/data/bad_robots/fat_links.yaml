# Malformed on purpose: links 2 m in radius
# Bruce, CSIRO's dynamic hexapod (Steindl et al., "Bruce - Design and
# Development of a Dynamic Hexapod Robot"). The single source of truth for
# the robot's geometry, masses and limits: the kinematics, the MuJoCo model
# and the URDF are all generated from this file.
#
# Units are SI. Body frame: x forward, y left, z up; origin on the centre line
# in the plane of the coxa pivots. Every value the paper does not give is
# marked "# assumed: reason". Schema: README.md, "Robot description".

name: bruce

mass:
  with_battery: 50.5      # kg, paper Table I
  without_battery: 47.18  # kg, paper Table I
  payload: 3.2            # kg, paper Table I
  payload_max: 5.0        # kg, paper "Sensor Payload": payloads up to 5 kg

# The paper's overall figures; `leggo model` sets what the description
# implies beside them.
reference:
  body_length: 1.0            # m, L_B in stance, paper Table I
  stance_width: 1.08          # m, W_B in stance, paper Table I
  body_height: 0.55           # m, H_B, paper Table I
  stance_overall_height: 0.8  # m, H_S, paper Table I
  workspace_length: 0.5       # m, tip workspace per leg, paper "Morphology Requirements"
  kinematic_top_speed: 1.4    # m/s, tripod, paper "Analysis"
  design_speed: 1.0           # m/s, paper abstract

actuator:                   # Apptronik P170 Orion linear SEA, paper Table II
  peak_force: 3200          # N
  continuous_force: 847     # N
  max_linear_speed: 0.277   # m/s
  # assumed: 20-40 Hz is what published linear SEAs of this class reach
  # (UT-SEA, Paine et al.); 30 Hz, the middle of that range.
  force_bandwidth: 30       # Hz
  # assumed: the actuator's fixed end 0.25 m from the joint; the lever is the
  # arm that turns peak force into peak torque (25 mm coxa and tibia, 35 mm
  # femur), perpendicular to the actuator at mid-range. The arm, and with it
  # the available torque, falls towards the joint limits.
  mount_distance: 0.25      # m
  thermal_time_constant: 60 # s; assumed: a minute, typical of BLDC windings
  armature: 0.01            # kg·m²; assumed: the spring decouples most of the rotor's inertia
  # assumed (no P170 Orion motor data is public): a 0.035 N·m/A BLDC on a
  # 2 mm-lead ball screw of 90 % efficiency, 2π × 0.9 × 0.035 / 0.002 ≈ 100 N/A;
  # the electrical power model is docs/design/plant.md's "Electrical power".
  force_constant: 100       # N/A
  winding_resistance: 0.2   # Ω; assumed: a 100-200 W BLDC's phase-to-phase resistance

body:
  # assumed: a box of the paper's body length L_B and height H_B, as wide as
  # the coxa pivots are apart, whose top stands at the paper's overall stance height
  # H_S = 0.8 m (0.39 m pivot height + 0.41 m).
  box_size: [1.0, 0.35, 0.55]
  box_centre: [0.0, 0.0, 0.135]  # assumed: see box_size (top at z = 0.41 m)
  com: [0.0, 0.0, 0.05]          # assumed: battery and actuators sit low in the body

stance:
  # assumed: the foot centre 0.365 m below the pivots puts the tibia vertical
  # with the femur level (q2 = 0, q3 = pi/2), mid-range for both joints; plus
  # the foot radius this is the body frame's height above the ground.
  height: 0.39
  neighbour_buffer: 0.1  # m, paper "Morphology Requirements"

legs:
  pivot_spacing: 0.3      # m, coxa pivots apart front to aft, paper "Morphology Requirements"
  pivot_half_width: 0.175 # assumed: W_B = 1.08 m = 2 x (0.175 m + 0.34 m reach + 0.025 m foot)
  pivot_height: 0.0       # m, the body frame's origin is the pivot plane (convention)
  foot_radius: 0.025      # assumed: a rubber foot of 50 mm diameter
  links:                  # paper Table I
    coxa: 0.065
    femur: 0.275
    tibia: 0.365
  joints:                 # limits: paper Table I; ratings: paper Table III
    coxa:
      min: -0.9
      max: 0.9
      peak_torque: 80
      continuous_torque: 21
      paper_max_speed: 8
    femur:
      min: -1.1
      max: 0.6
      peak_torque: 112
      continuous_torque: 30
      paper_max_speed: 11
    tibia:
      min: 0.4
      max: 2.4
      peak_torque: 80
      continuous_torque: 21
      paper_max_speed: 8
  link_masses:
    # assumed: "very light legs" (paper "Design overview"); 1.5 kg per leg
    # including the actuators' moving parts leaves 41.5 kg in the body.
    coxa: 0.5
    femur: 0.6
    tibia: 0.4
  link_radius: 2  # expect-error: legs.link_radius
  rows:
    # Rectilinear layout (paper): every coxa points straight sideways at q1 = 0.
    # The foothold splay moves front and rear footholds outwards along x so
    # that neighbouring workspaces can grow while keeping the paper's 0.1 m
    # buffer. The paper's 0.5 m per leg is out of reach with these links and
    # limits (README, "leggo model"); 0.21 m gives the longest common
    # workspace, 0.41 m: beyond it the front and rear legs' own reach binds.
    front:
      mount_yaw: 0.0          # rad, rectilinear
      foothold_reach: 0.34    # assumed: see pivot_half_width
      foothold_splay: 0.21    # assumed: see above
    middle:
      mount_yaw: 0.0
      foothold_reach: 0.34
      foothold_splay: 0.0
    rear:
      mount_yaw: 0.0
      foothold_reach: 0.34
      foothold_splay: 0.21    # assumed: mirrors the front row
