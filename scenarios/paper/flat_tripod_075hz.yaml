# Tripod at 0.75 Hz, 0.5 m/s: the step frequency the paper found to excite a
# lateral resonance with the leg impedances (paper, "Analysis", Fig. 13).
name: flat_tripod_0.75hz
description: Tripod gait, 0.75 Hz, 0.5 m/s commanded, 20 m on flat ground
robot: ../../config/robots/bruce.yaml
controller: ../../config/controller.yaml
gaits: ../../config/gaits.yaml
plant: ../../config/plants/realistic.yaml   # README, "Plant profiles" (ideal.yaml: the paper's equations taken literally)
terrain:
  type: flat
  friction: 0.9
gait: tripod
step_frequency: 0.75
command:
  - {t: 0.0}                 # stand for a second
  - {t: 1.0, vx: 0.5}
distance: 20.0               # m
duration: 60.0               # s at most
seed: 1
noise:
  joint_position: 1.0e-4     # rad; assumed: a 14-bit absolute encoder
  joint_velocity: 5.0e-3     # rad/s
  joint_torque: 0.2          # N·m; assumed: SEA spring deflection sensing
  imu_orientation: 2.0e-3    # rad; a MicroStrain GX5-class IMU
  imu_gyro: 1.0e-3           # rad/s
  imu_accel: 2.0e-2          # m/s²
  imu_gyro_bias: 5.0e-4
  imu_accel_bias: 1.0e-2
