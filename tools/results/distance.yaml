# What docs/results/distance.md tabulates from the campaign's runs.
title: Going the distance, on the odometry alone and with a slow SLAM's corrections
about: >-
  The closed loop on the realistic plant, each filter, walking 200 m
  straight (soak_200m: the commanded line held by the track hold) and the
  two paths (path_bends, path_rocks: walked by the path follower), once on
  its odometry alone and once with the plant's SLAM slowed to 1 Hz and
  delivered 0.2 s late, its poses fused into the map -> odom transform the
  track hold and the follower steer by. cross-track is MuJoCo's body
  against the commanded line (soak) or the path (paths); translation and
  yaw drift are the odometry's, which the corrections leave alone (REP
  105). The gyro's floor is what the gyro alone allows: the heading of an
  estimator that took the gyro's bias as the first stand showed it and
  from the first command on integrated the gyro with nothing to correct
  it, and the sideways error that heading leaves in an odometry otherwise
  exact ([metrics reference](../reference/metrics.md), state_estimation). Without an absolute
  heading no estimator beats it on average; against it the odometry's own
  heading error and the line's cross-track. Translation drift counts the
  height's error too (height drift). succeeded: the run ended at its
  distance or within the path's goal tolerance of the goal. Per cell: the median over the seeds, and the
  smallest and largest value. Evaluation seeds.
campaign: scenarios/campaigns/results/distance.yaml
success: true   # each cell's runs that reached the target or the goal (tools/report/campaign.py)
metrics:
  - {key: cross_track_rms_m, label: line cross-track RMS, unit: m}
  - {key: cross_track_max_m, label: line cross-track max, unit: m}
  - {key: path_following.cross_track_rms_m, label: path cross-track RMS, unit: m}
  - {key: path_following.cross_track_max_m, label: path cross-track max, unit: m}
  - {key: path_following.goal_error_m, label: goal error, unit: m}
  - {key: state_estimation.translation_drift_percent, label: odometry drift, unit: "% of distance"}
  - {key: state_estimation.yaw_drift_deg_per_m, label: odometry yaw drift, unit: °/m}
  - {key: state_estimation.vertical_drift_m, label: odometry height drift, unit: m}
  - {key: state_estimation.heading_error_max_deg, label: odometry heading error max, unit: °}
  - {key: state_estimation.gyro_floor_heading_error_max_deg, label: "gyro's floor: heading error max", unit: °}
  - {key: state_estimation.gyro_floor_lateral_drift_max_m, label: "gyro's floor: sideways error max", unit: m}
  - {key: localization.corrections.fused, label: corrections fused, unit: ""}
