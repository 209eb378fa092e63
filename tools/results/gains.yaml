# What docs/results/gains.md tabulates from the campaign's runs.
title: The Tip Controller's stiffness and damping against the series spring
about: >-
  Both controllers walk 20 m of flat ground at 0.5 m/s commanded on the
  realistic plant, with the task-frame stiffness kp (N/m) and damping kv
  (N·s/m) the variant's name gives on all three axes; kp1000_kv20 is
  config/controller.yaml as shipped, paper_era_kp5000_kv300 the gains used
  before the plant had its series spring. Per cell: the median over the
  seeds, and the smallest and largest value. Evaluation seeds.
campaign: scenarios/campaigns/results/gains.yaml
metrics:
  - {key: body_height_p2p_m, label: body height p2p, unit: m}
  - {key: lateral_velocity_rms_mps, label: lateral velocity RMS, unit: m/s}
  - {key: mean_speed_mps, label: mean speed, unit: m/s}
  - {key: tip_tracking_rms_m, label: tip tracking RMS, unit: m}
  - {key: cost_of_transport, label: cost of transport, unit: ""}
