# What docs/results/walk_plane.md tabulates from the campaign's runs.
title: Posing the body to the walk plane, holding it level, following faster
about: >-
  The closed loop walks each scenario on the realistic plant with the body
  posed to the plane through its footholds as shipped (posed), held level
  (level: walk_plane_share 0, bit for bit the closed loop before posing
  existed), and following a new plane with a third of the shipped time
  constant (quick_plane: walk_plane_time 0.5 s). Per cell: the median over
  the seeds, and the smallest and largest value. Evaluation seeds.
campaign: scenarios/campaigns/results/walk_plane.yaml
metrics:
  - {key: mean_speed_mps, label: mean speed, unit: m/s}
  - {key: lateral_velocity_rms_mps, label: lateral velocity RMS, unit: m/s}
  - {key: heading_change_deg, label: heading change, unit: °}
  - {key: cross_track_max_m, label: cross-track max, unit: m}
  - {key: body_pitch_rms_deg, label: pitch RMS, unit: °}
  - {key: cost_of_transport, label: cost of transport, unit: ""}
  - {key: thermal_load_peak.tibia, label: tibia thermal peak, unit: ""}
  - {key: joint_torque_peak_nm.tibia, label: tibia torque peak, unit: N·m}
