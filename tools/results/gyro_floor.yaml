# What docs/results/gyro_floor.md is: the 200 m soak's sideways error with
# the realistic plant's gyro and nothing better than it, drawn many times.
title: What the gyro alone allows over 200 m
about: >-
  The realistic plant's gyro (config/plants/realistic.yaml, its error drawn
  as src/sim/imu_model.cpp draws it) under the estimator that does best
  without an absolute heading on average: the gyro's floor of
  metrics.json (state_estimation.gyro_floor_*, [metrics
  reference](../reference/metrics.md)), which takes the bias as the first
  stand showed it and integrates the gyro from the first command on. The
  soak's stand, speed and distance are read from scenarios/soak_200m.yaml;
  the sideways error is the commanded speed times the sine of the heading
  error, integrated. 2 m is the cross-track bound the soak is held to. The
  evaluation runs' own floors, seed by seed, are on
  [distance.md](distance.md); a campaign there is ten of these draws.
script: tools/results/gyro_floor.py --bound 2
table: table.md
jobs: 1                # it runs one process
seeds: "none: Monte Carlo draws of the gyro's error (generator seed 1)"
section: Draws
note: "no robot simulated; the gyro's error model only"
