# Every experiment of the paper's "Performance Evaluation", for
# `leggo suite paper`. Scenario paths are relative to this file; the suite
# names the shipped scenarios and changes only what an experiment needs
# (name, description, step_frequency, distance).
name: paper
runs:
  - {scenario: ../flat_tripod.yaml, seeds: 5, video: true}   # 20 m at 0.5 m/s, five repeats (seeds 1-5); video of the first
  - {scenario: amble_sim.yaml}                               # the simulation test, amble 0.25 m/s
  - {scenario: ../qualification_course.yaml}                 # 25 m of rock, dirt, grass at 0.3 m/s
  - {scenario: ../tunnel_amble.yaml, distance: 15.0}         # m: 15 m into the mine, as far as Bruce went (paper, "Field Experiments")
  # Lateral velocity at 0.75 Hz against 1.0 Hz: the step frequency the paper
  # found to excite a lateral resonance (paper, "Analysis", Fig. 13).
  - {scenario: ../flat_tripod.yaml, name: flat_tripod_0.75hz, step_frequency: 0.75,
     description: "Tripod gait, 0.75 Hz, 0.5 m/s commanded, 20 m on flat ground"}   # Hz
# The highest commanded speed walked stably for 20 m: the flat tripod run at
# each speed, with the step frequency from the rule f = v * duty / stride
# (the 0.25 m stride of 0.5 m/s at 1.0 Hz kept; clamped to the controller's
# frequency range, above which the stride grows instead).
sweep:
  scenario: ../flat_tripod.yaml
  from: 0.5                # m/s
  to: 1.4
  step: 0.1
  stride: 0.25
