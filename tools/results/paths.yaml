# What docs/results/paths.md tabulates from the campaign's runs.
title: Paths walked by the path follower, on its own state estimate
about: >-
  Each run walks its scenario's path on the realistic plant, the controller's
  path follower turning it into twists against the state estimate (the
  closed loop's or the paper's controller, either filter), until the robot
  believes it has arrived. Everything here is scored from MuJoCo's body
  position: the cross-track error against the path's polyline, the distance
  from the goal at the end (within the path's goal_tolerance of 0.2 m: the
  goal reached), and the time to the goal over the path's length at its
  speed. What is left at the goal is the estimate's drift; the largest
  cross-track errors are where the follower cuts the bends. Per cell: the
  median over the seeds, and the smallest and largest value. Evaluation seeds.
campaign: scenarios/campaigns/results/paths.yaml
success: true   # each cell's runs that reached the goal (tools/report/campaign.py)
metrics:
  - {key: path_following.goal_error_m, label: goal error, unit: m}
  - {key: path_following.cross_track_rms_m, label: cross-track RMS, unit: m}
  - {key: path_following.cross_track_max_m, label: cross-track max, unit: m}
  - {key: path_following.time_ratio, label: time over length/speed, unit: ""}
  - {key: state_estimation.translation_drift_percent, label: translation drift, unit: "% of distance"}
  - {key: state_estimation.yaw_drift_deg_per_m, label: yaw drift, unit: °/m}
  - {key: mean_speed_mps, label: mean speed, unit: m/s}
