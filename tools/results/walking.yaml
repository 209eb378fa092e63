# What docs/results/walking.md tabulates from the campaign's runs.
title: Walking the shipped scenarios, both controllers on the realistic plant
about: >-
  Each run walks its scenario (its distance along the commanded path, or
  its duration; a stall ends it) on the
  realistic plant; each seed draws the plant's masses, springs and friction,
  the sensor noise and the rocks. Per cell: the median over the seeds, and
  the smallest and largest value. Evaluation seeds: none of these was used
  to tune anything. Simulated controllers compared on the same plant and
  seeds; the paper's hardware figures are in the paper's evaluation report.
campaign: scenarios/campaigns/results/walking.yaml
metrics:
  - {key: distance_m, label: walked, unit: m}
  - {key: mean_speed_mps, label: mean speed, unit: m/s}
  - {key: progress_ratio, label: progress / commanded path, unit: ""}
  - {key: cross_track_max_m, label: cross-track max, unit: m}
  - {key: heading_change_deg, label: heading change, unit: °}
  - {key: body_height_p2p_m, label: body height p2p, unit: m}
  - {key: body_height_p2p_detrended_m, label: body height p2p detrended, unit: m}
  - {key: body_roll_rms_deg, label: roll RMS, unit: °}
  - {key: cost_of_transport, label: cost of transport, unit: ""}
