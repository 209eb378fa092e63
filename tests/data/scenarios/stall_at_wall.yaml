# Walks into a 30 cm step, three times its swing height: the robot cannot
# get over it and stands at its foot walking in place. Exercises the stall:
# `leggo run` ends it after stall_after seconds with no progress along the
# commanded path, exit status 6 and target_reached: false.
name: stall_at_wall
robot: ../../../config/robots/bruce.yaml
controller: ../../../config/controller.yaml
gaits: ../../../config/gaits.yaml
terrain:
  type: flat
  length: 6.0                          # m
  features:
    - {type: step, at: 2.0, height: 0.3}   # m: a wall to the robot's legs
gait: tripod
step_frequency: 1.0
command:
  - {t: 0.0}
  - {t: 0.5, vx: 0.3}                  # m/s
distance: 5.0                          # m: beyond the wall
duration: 40.0                         # s at most
stall_after: 4.0                       # s without progress while walking
