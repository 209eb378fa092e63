# What docs/results/climbing.md tabulates from the campaign's runs.
title: Climbing blind and perceptive, with swings that rise for the steps found and a stumble reflex
about: >-
  The closed loop walks each scenario on the realistic plant, blind (no
  perception), with its swings raised for the step found between the feet's
  grounds and its stumble reflex as shipped (adaptive), with neither
  (fixed: the apex always swing_height, no reflex; bit for bit the closed
  loop before they existed), and with both and the lidar's elevation map
  (perceptive: footholds planned on the ground the map shows and moved off
  its edges, apexes over the highest ground on the way). progress is along the commanded path (a
  stalled run stops early); blocked is MuJoCo's count of swings pressed on
  a face of the ground for 20 ms or more on their way up or across, found
  the ones of them the reflex fired in, false alarms the swings it fired in
  that met no face. Per cell: the median over the seeds, and the smallest
  and largest value. Evaluation seeds.
campaign: scenarios/campaigns/results/climbing.yaml
metrics:
  - {key: progress_m, label: progress, unit: m}
  - {key: mean_speed_mps, label: mean speed, unit: m/s}
  - {key: cross_track_max_m, label: cross-track max, unit: m}
  - {key: stumble_detection.blocked, label: blocked swings, unit: ""}
  - {key: stumble_detection.found, label: found, unit: ""}
  - {key: stumble_detection.false_alarms, label: false alarms, unit: ""}
  - {key: step_found_peak_m, label: step found peak, unit: m}
  - {key: cost_of_transport, label: cost of transport, unit: ""}
  - {key: joint_speed.envelope_p99.tibia, label: tibia speed p99 / envelope, unit: ""}
