# Every key a scenario may set, each once, with plausible values: what
# `leggo describe scenario` loads to list them (and a runnable scenario).
name: every_key
description: every key of a scenario file, for the reference
robot: ../robots/bruce.yaml                # beside this file, then leggo's data folder
controller: ../controller.yaml
gaits: ../gaits.yaml
plant: ../plants/realistic.yaml
controller_overrides: {locomotion.swing_height: 0.12}   # m; any key of the controller file
plant_overrides: {joint_friction.coulomb: 1.5}       # N·m; any key of the plant profile
mode: closed_loop
estimator: linear_kf
terrain:
  type: course
  friction: 0.8                            # assumed: rubber on rock
  rock_height: 0.05                        # m
  rock_density: 3.0                        # 1/m²
  rock_shape: round                        # round bumps; block: square, rock_height tall
  dirt_height: 0.03                        # m
  grass_softness: 0.05                     # s
  grass_depth: 0.05                        # m
  length: 20.0                             # m (a course takes its length from its segments)
  width: 6.0                               # m
  wall_height: 1.0                         # m (a tunnel's)
  start_pad: 2.0                           # m
  segments:
    - {surface: rock, length: 8}           # m
    - {surface: grass, length: 8}          # m
  features:
    - {type: ramp, at: 3.0, length: 2.0, angle: 5}     # m, m, deg
    - {type: ramp, at: 5.0, length: 2.0, angle: -5}
    - {type: step, at: 7.0, height: 0.05}              # m
    - {type: stairs, at: 7.5, rise: 0.04, run: 0.3, count: 2}
    - {type: step, at: 8.1, height: -0.13}
    - {type: box, at: 9.0, y: 1.5, size: [0.2, 0.2, 0.1]}
gait: tripod
step_frequency: 1.0                        # Hz
command:
  - {t: 0.0, vx: 0.3}                      # s, m/s
  - {t: 2.0, vx: 0.3, vy: 0.05, wz: 0.05}  # s, m/s, m/s, rad/s
duration: 30                               # s
distance: 10                               # m
seed: 3
plant_seed: 4                # another robot (model error draw) than the seed would give
terrain_seed: 5              # other rocks than the seed would give
payload: {mass: 2.0, position: [0.01, 0.0, 0.05], known: false}   # kg, m
pushes:
  - {t: 5.0, duration: 0.2, force: [0, 100, 0]}                  # s, s, N
faults:
  - {t: 10.0, duration: 2.0, type: weak, leg: FL, joint: femur, fraction: 0.3}
  - {t: 10.0, type: encoder_noise, leg: FL, joint: femur, noise: 0.01}   # rad
  - {t: 12.0, type: torque_bias, leg: MR, joint: tibia, bias: 3.0}      # N·m
  - {t: 14.0, duration: 0.5, type: imu_dropout}
noise:
  joint_position: 0.001                    # rad
  joint_velocity: 0.01                     # rad/s
  joint_torque: 0.5                        # N·m
  imu_orientation: 0.002                   # rad
  imu_gyro: 0.001                          # rad/s
  imu_accel: 0.05                          # m/s²
  imu_gyro_bias: 0.0005                    # rad/s
  imu_accel_bias: 0.01                     # m/s²
fall: {height: 0.2, tilt: 0.8}             # m, rad
