# 20 m across a 10 deg side slope at the course speed, the closed loop (issue
# "Bruce climbs"): the ground rises to the robot's left, so the walk plane
# rolls the body with its feet and the downhill legs carry more of the load.
name: side_slope_10deg
description: 20 m across a 10 deg side slope (rising to the left), 0.3 m/s, tripod 1.0 Hz, the closed loop
robot: ../config/robots/bruce.yaml
controller: ../config/controller.yaml
mode: closed_loop
gaits: ../config/gaits.yaml
plant: ../config/plants/realistic.yaml   # README, "Plant profiles"
terrain:
  type: flat
  friction: 0.8        # assumed: rubber on concrete, rock and dirt; the realistic plant draws ±25 % around it
  side_slope: 10.0     # deg, positive rising to +y; the issue's side slope
  length: 22.0         # m after the start pad
  width: 6.0           # m; wide enough that a sideways drift stays on the slope
gait: tripod
step_frequency: 1.0
command:
  - {t: 0.0}
  - {t: 1.0, vx: 0.3}
distance: 20.0         # m
duration: 100.0        # s at most
seed: 1
noise:
  joint_position: 1.0e-4     # rad; assumed: a 14-bit absolute encoder
  joint_velocity: 5.0e-3     # rad/s
  joint_torque: 0.2          # N·m; assumed: SEA spring deflection sensing
