name: ../x
robot: /dev/zero
seed: 1.5
command: [{t: 0, vx: 1e308}]
