name: cross_file
robot: ../config/robots/bruce.yaml
controller: ../config/controller.yaml
gaits: ../config/gaits.yaml
terrain: {type: flat, friction: 1e-320}
gait: tripod
step_frequency: "1.0"
command: [{t: 0, vx: 0x1}, {t: 1e-300, vx: 0.3}]
duration: 20
payload: 30
fall: {tilt: 1e-320, height: 010}
faults:
  - {t: 5, type: limp, leg: FL, joint: femur}
  - {t: 6, type: locked, leg: FL, joint: femur}
