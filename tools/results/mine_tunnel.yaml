# What docs/results/mine_tunnel.md tabulates from the campaign's runs.
title: A mine drive by path, 100 m of tunnel with SLAM at 2 Hz
about: >-
  mine_tunnel_100m on the realistic plant: 100 m of tunnel 3 m wide with
  two 20° bends, a rocky uneven floor, three rubble patches of 6-10 cm and a
  4° grade, walked by the closed loop's path follower at 0.4 m/s along the
  tunnel's centre line, the SLAM payload's poses (2 Hz) fused into the map
  -> odom transform it steers by. Each filter. Wall contact is MuJoCo's: any
  part of the robot touching a wall. time ratio: the time to the goal over
  the path's length at its speed (1: the speed asked throughout; the issue
  asks for at most 1.2). succeeded: ended within the goal tolerance of the
  goal. Per cell: the median over the seeds, and the smallest and largest
  value. Evaluation seeds.
campaign: scenarios/campaigns/results/mine_tunnel.yaml
success: true   # each cell's runs that reached the goal (tools/report/campaign.py)
metrics:
  - {key: path_following.time_ratio, label: time ratio, unit: ""}
  - {key: path_following.cross_track_rms_m, label: cross-track RMS, unit: m}
  - {key: path_following.cross_track_max_m, label: cross-track max, unit: m}
  - {key: path_following.goal_error_m, label: goal error, unit: m}
  - {key: wall_contact_s, label: wall contact, unit: s}
  - {key: wall_touches, label: wall touches, unit: ""}
  - {key: stumbles, label: stumbles, unit: ""}
  - {key: localization.corrections.fused, label: corrections fused, unit: ""}
