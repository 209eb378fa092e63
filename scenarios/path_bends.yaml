# A path instead of a twist: 24 m on flat ground with a left bend of 90 deg,
# a right bend of 45 deg and a goal heading, walked by the controller's path
# follower (config/controller.yaml, path_follower) on its own state estimate,
# the way an autonomy stack's plan is walked.
name: path_bends
description: Path of 24 m with two bends and a goal heading, flat ground, tripod 1.0 Hz at 0.5 m/s
robot: ../config/robots/bruce.yaml
controller: ../config/controller.yaml
gaits: ../config/gaits.yaml
plant: ../config/plants/realistic.yaml   # README, "Plant profiles"
terrain:
  type: flat
  friction: 0.8        # assumed: rubber on concrete, rock and dirt; the realistic plant draws ±25 % around it
  length: 30.0         # m of ground ahead of the start pad
gait: tripod
step_frequency: 1.0
path:
  speed: 0.5           # m/s; the paper's headline speed (flat_tripod)
  goal_tolerance: 0.2  # m; assumed: a body half-width, what a docking goal needs
  start: 1.0           # s; stand for a second first, as flat_tripod does
  points:              # world frame, m; the robot starts at the origin facing +x
    - {x: 0.0, y: 0.0}
    - {x: 8.0, y: 0.0}
    - {x: 8.0, y: 6.0}           # the left bend, 90 deg
    - {x: 14.0, y: 12.0}         # the right bend, 45 deg
    - {x: 16.0, y: 12.0, heading: 0.0}
duration: 120.0        # s at most: twice the path at its speed
seed: 1
noise:
  joint_position: 1.0e-4     # rad; assumed: a 14-bit absolute encoder
  joint_velocity: 5.0e-3     # rad/s
  joint_torque: 0.2          # N·m; assumed: SEA spring deflection sensing
