# Rocks up to 20 cm at 0.3 m/s, tripod at 1.0 Hz, the closed loop (issue
# "Bruce climbs"): twice the closed-loop issue's rocks; the swings rise for
# the steps the feet find (docs/design/climbing.md).
name: rocks_20cm
description: 20 m of rocks up to 20 cm at 0.3 m/s, tripod 1.0 Hz, the closed loop
robot: ../config/robots/bruce.yaml
controller: ../config/controller.yaml
mode: closed_loop
gaits: ../config/gaits.yaml
plant: ../config/plants/realistic.yaml   # README, "Plant profiles" (ideal.yaml: the paper's equations taken literally)
terrain:
  type: rough
  friction: 0.8        # assumed: rubber on concrete, rock and dirt; the realistic plant draws ±25 % around it
  rock_height: 0.20
  rock_density: 2.0
  length: 22.0
  width: 4.0
gait: tripod
step_frequency: 1.0
command:
  - {t: 0.0}
  - {t: 1.0, vx: 0.3}
distance: 20.0
duration: 100.0
seed: 1
noise:
  joint_position: 1.0e-4
  joint_velocity: 5.0e-3
  joint_torque: 0.2
