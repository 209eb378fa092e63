# 20 m through a field of 15 cm blocks at the course speed, the closed loop
# (issue "Bruce climbs"): flat-topped, square, turned at random, 10-50 cm
# across, one per square metre; the terrain seed places them.
name: box_field_15cm
description: 20 m through a field of 15 cm blocks (one per m²) at 0.3 m/s, tripod 1.0 Hz, the closed loop
robot: ../config/robots/bruce.yaml
controller: ../config/controller.yaml
mode: closed_loop
gaits: ../config/gaits.yaml
plant: ../config/plants/realistic.yaml   # README, "Plant profiles"
terrain:
  type: rough
  friction: 0.8        # assumed: rubber on concrete, rock and dirt; the realistic plant draws ±25 % around it
  rock_shape: block
  rock_height: 0.15    # m; the issue's box field
  rock_density: 1.0    # 1/m²; assumed: half the rocks' density, a block being larger than most rocks
  dirt_height: 0.0     # m; firm, level ground between the blocks
  length: 22.0         # m after the start pad
  width: 4.0           # m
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
