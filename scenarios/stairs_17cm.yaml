# Five 17 cm stairs up, a landing and five down, 30 cm treads (issue
# "Bruce climbs"), at 0.3 m/s, the closed loop, blind: the swing rises from
# the steps it has found and from a stumble (README, "The closed loop").
name: stairs_17cm
description: Five 17 cm stairs up with 30 cm treads, a 2 m landing, five down, 0.3 m/s, the closed loop
robot: ../config/robots/bruce.yaml
controller: ../config/controller.yaml
mode: closed_loop
gaits: ../config/gaits.yaml
plant: ../config/plants/realistic.yaml   # README, "Plant profiles"
terrain:
  type: flat
  friction: 0.8        # assumed: rubber on concrete, rock and dirt; the realistic plant draws ±25 % around it
  length: 10.0                 # m after the start pad
  width: 8.0                   # m; wide enough that a sideways drift stays on the stairs
  features:
    - {type: stairs, at: 2.0, rise: 0.17, run: 0.3, count: 5}    # m, m: up to 0.85 m
    - {type: stairs, at: 5.5, rise: -0.17, run: 0.3, count: 5}   # back to the start's level
gait: tripod
step_frequency: 1.0
command:
  - {t: 0.0}
  - {t: 1.0, vx: 0.3}
distance: 10.0                 # m
duration: 90.0                 # s at most
seed: 1
noise:
  joint_position: 1.0e-4     # rad; assumed: a 14-bit absolute encoder
  joint_velocity: 5.0e-3     # rad/s
  joint_torque: 0.2          # N·m; assumed: SEA spring deflection sensing
