# A slalom path over rough ground: rough_terrain's rocks up to 5 cm, 20 m
# of ground, a path weaving a metre either side of its middle, walked at
# 0.3 m/s by the controller's path follower on its own state estimate.
name: path_rocks
description: Slalom path over 20 m of rocks up to 5 cm at 0.3 m/s, tripod 1.0 Hz
robot: ../config/robots/bruce.yaml
controller: ../config/controller.yaml
gaits: ../config/gaits.yaml
plant: ../config/plants/realistic.yaml   # README, "Plant profiles"
terrain:
  type: rough
  friction: 0.8        # assumed: rubber on concrete, rock and dirt; the realistic plant draws ±25 % around it
  rock_height: 0.05    # m, as rough_terrain
  rock_density: 2.0    # rocks per m², as rough_terrain
  length: 22.0         # m
  width: 4.0           # m: the path keeps a metre inside either edge
gait: tripod
step_frequency: 1.0
path:
  speed: 0.3           # m/s, as rough_terrain
  goal_tolerance: 0.2  # m; assumed: a body half-width, as path_bends
  start: 1.0           # s standing first
  points:              # world frame, m; the robot starts at the origin facing +x
    - {x: 0.0, y: 0.0}
    - {x: 4.0, y: 0.0}
    - {x: 8.0, y: 1.0}
    - {x: 12.0, y: -1.0}
    - {x: 16.0, y: 1.0}
    - {x: 20.0, y: 0.0}
duration: 120.0        # s at most: half as long again as the path at its speed
seed: 1
noise:
  joint_position: 1.0e-4     # rad; assumed: a 14-bit absolute encoder
  joint_velocity: 5.0e-3     # rad/s
  joint_torque: 0.2          # N·m; assumed: SEA spring deflection sensing
