# Every experiment of the paper's "Performance Evaluation", for
# `leggo suite paper`. Scenario paths are relative to this file.
name: paper
runs:
  - {scenario: flat_tripod.yaml, seeds: 5, video: true}    # 20 m at 0.5 m/s, five repeats (seeds 1-5); video of the first
  - {scenario: amble_sim.yaml}                             # the simulation test, amble 0.25 m/s
  - {scenario: qualification_course.yaml}                  # 25 m of rock, dirt, grass at 0.3 m/s
  - {scenario: tunnel_amble.yaml}                          # 15 m of tunnel, amble 0.75 Hz at 0.3 m/s
  - {scenario: flat_tripod_075hz.yaml}                     # lateral velocity at 0.75 Hz against 1.0 Hz
# The highest commanded speed walked stably for 20 m: the flat tripod run at
# each speed, with the step frequency from the rule f = v * duty / stride
# (the 0.25 m stride of 0.5 m/s at 1.0 Hz kept; clamped to the controller's
# frequency range, above which the stride grows instead).
sweep:
  scenario: flat_tripod.yaml
  from: 0.5                # m/s
  to: 1.4
  step: 0.1
  stride: 0.25
