# docs/results/paths.md: scenario paths walked by the controller's path
# follower, both controllers and both state estimators, on flat ground with
# bends and over rocks in a slalom — evaluation seeds 1001-1010.
# `tools/results/publish.py tools/results/paths.yaml` runs it.
name: paths
seeds: 10
first_seed: 1001
purpose: evaluation   # evaluation seeds only: a development seed here is refused
grid:
  scenario: [../../path_bends.yaml, ../../path_rocks.yaml]
  controller: [closed_loop, paper]
  estimator: [linear_kf, invariant_ekf]
