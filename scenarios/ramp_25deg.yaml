# A 25 deg ramp up and down on firm ground (issue "Bruce climbs") at the
# course speed, the closed loop: the walk plane's tilt limit (20 deg) leaves
# the body 5 deg short of the slope.
name: ramp_25deg
description: A 25 deg ramp up, a plateau and a 25 deg ramp down, 0.3 m/s
robot: ../config/robots/bruce.yaml
controller: ../config/controller.yaml
gaits: ../config/gaits.yaml
plant: ../config/plants/realistic.yaml   # README, "Plant profiles"
terrain:
  type: flat
  friction: 0.8        # assumed: rubber on concrete, rock and dirt; the realistic plant draws ±25 % around it
  length: 12.0                 # m after the start pad
  width: 8.0                   # m; wide enough that a sideways drift stays on the features
  features:
    - {type: ramp, at: 2.5, length: 3.0, angle: 25}    # m, m, deg: climbs 1.40 m
    - {type: ramp, at: 7.0, length: 3.0, angle: -25}   # back to the start's level
gait: tripod
step_frequency: 1.0
command:
  - {t: 0.0}
  - {t: 1.0, vx: 0.3}
distance: 12.0                 # m
duration: 90.0                 # s at most
seed: 1
noise:
  joint_position: 1.0e-4     # rad; assumed: a 14-bit absolute encoder
  joint_velocity: 5.0e-3     # rad/s
  joint_torque: 0.2          # N·m; assumed: SEA spring deflection sensing
