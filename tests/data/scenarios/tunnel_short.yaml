# The mine tunnel for three seconds, for the camera tests: the viewer's and
# the video's view must show the robot between the walls, not a wall.
name: tunnel_short
description: Mine tunnel (as scenarios/tunnel_amble.yaml), 3 s
robot: ../../../config/robots/bruce.yaml
controller: ../../../config/controller.yaml
gaits: ../../../config/gaits.yaml
plant: ../../../config/plants/realistic.yaml
terrain:
  type: tunnel
  friction: 0.8
  length: 22.0               # m of tunnel
  width: 3.0                 # m between the walls
  wall_height: 1.5           # m
  rock_height: 0.04          # m
  rock_density: 1.0          # rocks per m²
  dirt_height: 0.03          # m
gait: amble
step_frequency: 0.75         # Hz
command:
  - {t: 0.0}
  - {t: 1.0, vx: 0.3}        # m/s
duration: 3.0                # s
seed: 1
