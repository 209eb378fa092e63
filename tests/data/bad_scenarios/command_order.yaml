name: bad
robot: ../../../config/robots/bruce.yaml
controller: ../../../config/controller.yaml
gaits: ../../../config/gaits.yaml
terrain:
  type: flat
gait: tripod
step_frequency: 1.0
command:
  - {t: 2.0, vx: 0.3}
  - {t: 1.0, vx: 0.5}
duration: 5.0
