# What docs/results/estimators.md tabulates from the campaign's runs.
title: The linear Kalman filter and the invariant EKF on the same walks
about: >-
  Each run walks its scenario's distance on the realistic plant. With the
  paper's controller the estimate steers nothing, so the two filters' rows
  of a scenario and seed are the same walk, estimated twice; with the
  closed loop the estimate steers the walk. Per cell: the median over the
  seeds, and the smallest and largest value. Evaluation seeds: none of
  these was used to tune anything.
campaign: scenarios/campaigns/results/estimators.yaml
metrics:
  - {key: state_estimation.translation_drift_percent, label: translation drift, unit: "% of distance"}
  - {key: state_estimation.yaw_drift_deg_per_m, label: yaw drift, unit: °/m}
  - {key: state_estimation.vertical_drift_m, label: vertical drift, unit: m}
  - {key: state_estimation.velocity_rmse_mps, label: velocity RMSE, unit: m/s}
  - {key: cross_track_max_m, label: cross-track max, unit: m}
  - {key: body_height_p2p_m, label: body height p2p, unit: m}
