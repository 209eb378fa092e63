# What docs/results/plant_sensitivity.md tabulates from the campaign's runs.
title: The realistic plant's parameters, one at a time, under the paper's controller
about: >-
  The paper's controller walks 20 m of flat ground at 0.5 m/s commanded, at
  1.0 Hz and at 0.75 Hz (the paper's Fig. 13 pair), on the realistic plant
  as shipped and with one of its parameters changed (the variant's name
  says which, and to what): the reflected mass, the drive's force loop and
  the spring within their sourced ranges; the latency and the velocity
  filter beyond them, to show how sensitive the figures are. Each seed also
  draws the model error. Per cell: the median over the seeds, and the
  smallest and largest value. Evaluation seeds. The paper's hardware
  figures are in the paper evaluation's report (`leggo suite paper`).
campaign: scenarios/campaigns/results/plant_sensitivity.yaml
metrics:
  - {key: body_height_p2p_m, label: body height p2p, unit: m}
  - {key: mean_speed_mps, label: mean speed, unit: m/s}
  - {key: lateral_velocity_rms_mps, label: lateral velocity RMS, unit: m/s}
  - {key: joint_torque_rms_nm.femur, label: femur torque RMS, unit: N·m}
  - {key: thermal_load_peak.femur, label: femur thermal peak, unit: ""}
