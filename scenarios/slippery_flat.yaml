# Slipping feet (issue "Going the distance"): the paper's headline walk, 30 m
# at 0.5 m/s, on ground with little grip, the closed loop steering by its
# estimate. Wet rock or mud under rubber: the feet slide at touchdown and
# as they unload, which the estimator must not read as the body turning.
name: slippery_flat
description: Tripod gait, 1.0 Hz, 0.5 m/s commanded, 30 m on flat ground with friction 0.3, the closed loop
robot: ../config/robots/bruce.yaml
controller: ../config/controller.yaml
mode: closed_loop
gaits: ../config/gaits.yaml
plant: ../config/plants/realistic.yaml   # README, "Plant profiles"
terrain:
  type: flat
  friction: 0.3        # assumed: rubber on wet rock or mud; the realistic plant draws ±25 % around it
gait: tripod
step_frequency: 1.0
command:
  - {t: 0.0}                 # stand for a second
  - {t: 1.0, vx: 0.5}
distance: 30.0               # m
duration: 90.0               # s at most
seed: 1
noise:
  joint_position: 1.0e-4     # rad; assumed: a 14-bit absolute encoder
  joint_velocity: 5.0e-3     # rad/s
  joint_torque: 0.2          # N·m; assumed: SEA spring deflection sensing
