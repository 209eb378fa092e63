name: bad
robot: ../../../config/robots/bruce.yaml
controller: ../../../config/controller.yaml
mode: open_loop
gaits: ../../../config/gaits.yaml
terrain:
  type: flat
gait: tripod
step_frequency: 1.0
command:
  - {t: 0.0, vx: 0.3}
duration: 5.0
