# docs/results/distance.md: going the distance — the 200 m soak walked on
# the odometry alone, and with a slow SLAM's poses (1 Hz, 0.2 s late)
# fused into the map -> odom transform; and the two paths likewise. Both
# state estimators. Evaluation seeds 1001-1010.
# `tools/results/publish.py tools/results/distance.yaml` runs it.
name: distance
seeds: 10
first_seed: 1001
purpose: evaluation   # evaluation seeds only: a development seed here is refused
grid:
  scenario: [../../soak_200m.yaml, ../../path_bends.yaml, ../../path_rocks.yaml]
  variant:
    odometry: {}                                        # config/controller.yaml: localization off
    slam_1hz: {controller.localization.enabled: true, plant.slam.rate: 1, plant.slam.latency: 0.2}  # Hz, s
  controller: [closed_loop]
  estimator: [linear_kf, invariant_ekf]
