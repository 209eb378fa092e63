# Counts the standing robot as fallen at once (fall height above its stance
# height): exercises `leggo run`'s fall path and exit status 3.
name: fall_at_once
robot: ../../../config/robots/bruce.yaml
controller: ../../../config/controller.yaml
gaits: ../../../config/gaits.yaml
terrain: {type: flat}
gait: tripod
step_frequency: 1.0
command:
  - {t: 0.0, vx: 0.3}
duration: 2.0
fall: {height: 0.6}
