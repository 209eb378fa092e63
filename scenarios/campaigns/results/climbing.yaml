# docs/results/climbing.md: the closed loop climbing blind with its swings
# raised for the steps it finds and its stumble reflex (adaptive, as
# shipped), without them (fixed: bit for bit the closed loop before they
# existed), and with the lidar's elevation map as well (perceptive) —
# evaluation seeds 1001-1010.
# `tools/results/publish.py tools/results/climbing.yaml` runs it.
name: climbing
seeds: 10
first_seed: 1001
purpose: evaluation   # evaluation seeds only: a development seed here is refused
grid:
  scenario: [../../stairs_10cm.yaml, ../../stairs_15cm.yaml, ../../stairs_17cm.yaml, ../../steps_8cm.yaml,
             ../../ramp_25deg.yaml, ../../rocks_20cm.yaml, ../../box_field_15cm.yaml, ../../side_slope_10deg.yaml,
             ../../flat_tripod.yaml]
  variant:
    adaptive: {}                                                # config/controller.yaml
    fixed: {controller.terrain_adaptation.step_clearance: 0, controller.terrain_adaptation.swing_height_max: 0.1,
            controller.terrain_adaptation.stumble_raise: 0}     # m, m, m: apex always swing_height, no reflex
    perceptive: {controller.perception.enabled: true}          # the plant's height_scan into the elevation map
  controller: [closed_loop]
