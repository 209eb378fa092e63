# What docs/results/joint_speeds.md tabulates from the campaign's runs.
title: Joint speeds against the envelope and the cost of transport, both controllers on the realistic plant
about: >-
  Each run walks 20 m of flat ground at its commanded speed (the command
  limiter caps it where the joints' envelope would be passed: the
  walked speed shows where). A joint's envelope is the actuator's linear
  speed over the linkage's moment arm at the joint's angle, what the drive
  can reach (`leggo model`); 1 is the envelope, and the target is a 99th
  percentile at most 1 and a peak at most 1.05 over the walking ticks of
  every joint of the type. The cost of transport is given twice: mechanical
  (the joints' |τ q̇| over m g d) and electrical (what the drives draw over
  m g d: the motors' work, none regenerated, and their copper loss, from the
  robot description's assumed motor constants; docs/design/plant.md,
  "Electrical power"). Per cell: the median over the seeds, and the
  smallest and largest value. Evaluation seeds: none of these was used to
  tune anything.
campaign: scenarios/campaigns/results/joint_speeds.yaml
metrics:
  - {key: mean_speed_mps, label: walked speed, unit: m/s}
  - {key: joint_speed.envelope_p99.coxa, label: coxa p99 / envelope, unit: ""}
  - {key: joint_speed.envelope_p99.femur, label: femur p99 / envelope, unit: ""}
  - {key: joint_speed.envelope_p99.tibia, label: tibia p99 / envelope, unit: ""}
  - {key: joint_speed.envelope_peak.coxa, label: coxa peak / envelope, unit: ""}
  - {key: joint_speed.envelope_peak.femur, label: femur peak / envelope, unit: ""}
  - {key: joint_speed.envelope_peak.tibia, label: tibia peak / envelope, unit: ""}
  - {key: joint_speed.peak_radps.tibia, label: tibia peak, unit: rad/s}
  - {key: cost_of_transport, label: mechanical cost of transport, unit: ""}
  - {key: electrical_cost_of_transport, label: electrical cost of transport, unit: ""}
  - {key: electrical_power_mean_w, label: electrical power, unit: W}
