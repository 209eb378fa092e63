# What docs/results/speed_rocks.md tabulates from the campaign's runs.
title: Where each controller fails, speed against rock height
about: >-
  Each run walks 10 m of rough ground (`rocks_10cm` with its tallest rock
  set per cell) at the commanded speed, the paper's controller and the
  closed loop on the realistic plant, each blind (perception off, the
  shipped controller file) and perceptive (`perception.enabled`: the
  plant's height scan into the elevation map, which places footholds off
  edges and sets each swing's apex); each seed draws the plant and the
  rocks. A run succeeds when it walks the 10 m without a fall, at least
  90 % of the commanded speed and within 0.3 m of its path (the campaign
  file's `success`). Per cell: the runs that succeeded, with the 95 %
  Wilson interval of the success rate, and the median over the seeds of
  each metric with its smallest and largest value. Evaluation seeds.
campaign: scenarios/campaigns/speed_rocks.yaml
success: true
metrics:
  - {key: walked_commanded_ratio, label: walked / commanded, unit: ""}
  - {key: mean_speed_mps, label: mean speed, unit: m/s}
  - {key: cross_track_max_m, label: cross-track max, unit: m}
  - {key: limited_speed_mps, label: speed the limiter allowed, unit: m/s}
