name: empty_segments
robot: ../config/robots/bruce.yaml
controller: ../config/controller.yaml
gaits: ../config/gaits.yaml
terrain:
  type: course
  segments: []
gait: tripod
step_frequency: 1.0
command: [{t: 0, vx: 0.3}]
duration: 20
payload: {mass: 5.0, known: false}
