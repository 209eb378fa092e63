# A long straight walk: 200 m on flat ground at the paper's headline speed,
# where the odometry's heading drift, not the gait, decides where the robot
# ends up (the cross-track error against the commanded line). Run it with
# the controller's localization enabled to see a SLAM's corrections hold it
# (docs/design/paths.md, "Pose corrections").
name: soak_200m
description: 200 m straight on flat ground, tripod 1.0 Hz at 0.5 m/s
robot: ../config/robots/bruce.yaml
controller: ../config/controller.yaml
gaits: ../config/gaits.yaml
plant: ../config/plants/realistic.yaml   # README, "Plant profiles"
terrain:
  type: flat
  friction: 0.8        # assumed: rubber on concrete, rock and dirt; the realistic plant draws ±25 % around it
  length: 210.0        # m of ground ahead of the start pad
gait: tripod
step_frequency: 1.0
command:
  # Ten seconds standing first, as a long walk starts: the gyro's bias is
  # measured while the robot stands still, and a second of it leaves the
  # body's settling sway in the mean (docs/design/state-estimation.md).
  - {t: 0.0}                 # assumed: 10 s standing
  - {t: 10.0, vx: 0.5}
distance: 200.0              # m
duration: 490.0              # s at most: 10 s standing, then 200 m at 0.5 m/s is 400 s
seed: 1
noise:
  joint_position: 1.0e-4     # rad; assumed: a 14-bit absolute encoder
  joint_velocity: 5.0e-3     # rad/s
  joint_torque: 0.2          # N·m; assumed: SEA spring deflection sensing
