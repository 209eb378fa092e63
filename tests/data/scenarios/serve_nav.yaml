# For the serve/nav_client test (tests/cli/serve_nav.cmake): flat ground,
# the tripod at 1 Hz, the controller's localization on, so that the SLAM
# poses a navigation stack publishes are fused into map -> odom.
name: serve_nav
robot: ../../../config/robots/bruce.yaml
controller: ../../../config/controller.yaml
gaits: ../../../config/gaits.yaml
plant: ../../../config/plants/realistic.yaml
controller_overrides:
  localization.enabled: true
  localization.max_latency: 2.0   # s: DDS on a loaded 2-core machine, as test_serve_loop
terrain:
  type: flat
  friction: 0.8              # assumed: as flat_tripod.yaml
gait: tripod
step_frequency: 1.0          # Hz
command:
  - {t: 0.0}                 # serve walks the plan; this is for `leggo run`
duration: 60.0               # s
seed: 1
noise:
  joint_position: 1.0e-4     # rad; assumed: as flat_tripod.yaml
  joint_velocity: 5.0e-3     # rad/s
  joint_torque: 0.2          # N·m
