# What docs/results/slipping_feet.md tabulates from the campaign's runs.
title: Whose heading, the gyro's or the stance feet's, where feet slip and over 200 m
about: >-
  The closed loop on the realistic plant, each filter, on ground with
  friction 0.3 (slippery_flat, 30 m), up and down the 10 cm stairs
  (stairs_10cm) and 200 m straight (soak_200m, ten seconds standing
  first). gyro_heading is the shipped estimator: the heading is the gyro's,
  its bias measured standing still, and the stance feet's corrections leave
  it alone (a consider state); feet_heading lets the feet's corrections turn
  it and the vertical gyro bias, as the estimators did before. Both variants
  weigh each foot by its contact probability and refuse a foot whose
  velocity the others outvote. Heading errors are the estimate's against
  MuJoCo's body, every tick; "where the IMU is within 1°" takes only the
  ticks where the IMU's own heading is within 1° of the truth (blank where
  it never is). The gyro's floor is the heading of an estimator that took
  the gyro's bias as the first stand showed it and then had nothing but
  the gyro ([metrics reference](../reference/metrics.md),
  state_estimation): without slipping feet to fear, what the feet would
  have to beat. cross-track is the body against the commanded line. Per
  cell: the median over the seeds, and the smallest and largest value.
  Evaluation seeds.
campaign: scenarios/campaigns/results/slipping_feet.yaml
success: true   # each cell's runs that reached the target (tools/report/campaign.py)
metrics:
  - {key: state_estimation.heading_error_rms_deg, label: heading error RMS, unit: °}
  - {key: state_estimation.heading_error_max_deg, label: heading error max, unit: °}
  - {key: state_estimation.heading_error_max_where_imu_within_1deg, label: "heading error max where the IMU is within 1°", unit: °}
  - {key: state_estimation.imu_heading_error_max_deg, label: IMU heading error max, unit: °}
  - {key: state_estimation.gyro_floor_heading_error_max_deg, label: "gyro's floor: heading error max", unit: °}
  - {key: state_estimation.yaw_drift_deg_per_m, label: yaw drift, unit: °/m}
  - {key: state_estimation.translation_drift_percent, label: translation drift, unit: "% of distance"}
  - {key: cross_track_max_m, label: cross-track max, unit: m}
