name: faults
robot: ../config/robots/bruce.yaml
controller: ../config/controller.yaml
gaits: ../config/gaits.yaml
terrain: {type: flat}
gait: tripod
step_frequency: 1.0
command: [{t: 0, vx: 0.3}]
duration: 20
faults:
  - {t: 2, type: broken_linkage, leg: RL, joint: tibia}
  - {t: 3, type: weak, leg: MR, joint: femur, fraction: 0.3, duration: 1}
  - {t: 4, type: encoder_noise, leg: FL, joint: coxa, noise: 0.05}
  - {t: 5, type: torque_bias, leg: FR, joint: tibia, bias: -10}
  - {t: 6, type: imu_dropout, duration: 0.5}
