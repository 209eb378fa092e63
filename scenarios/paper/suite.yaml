# Every experiment of the paper's "Performance Evaluation", for
# `leggo suite paper`. Scenario paths are relative to this file; the suite
# names the shipped scenarios and changes only what an experiment needs
# (name, description, step_frequency, distance).
name: paper
# Every run below, once per variant (runs/VARIANT/NAME): the paper's
# controller and the closed loop on the realistic plant, and the paper's
# controller on the ideal plant, the baseline measured before the plant was
# made honest (README, "Plant profiles"); it has no randomization, so one
# seed of each repeated run.
variants:
  - {name: paper, mode: paper}
  - {name: closed_loop, mode: closed_loop}
  - {name: ideal, mode: paper, plant: ../../config/plants/ideal.yaml, video: false, seeds: 1}
runs:
  # Evaluation seeds (1001 and up, CONTRIBUTING.md): none was tuned on. Ten
  # of each repeated experiment: the report's verdicts take ten.
  - {scenario: ../flat_tripod.yaml, seeds: 10, first_seed: 1001, video: true}   # 20 m at 0.5 m/s; video of the first
  - {scenario: amble_sim.yaml, first_seed: 1001}             # the simulation test, amble 0.25 m/s
  - {scenario: ../qualification_course.yaml, first_seed: 1001, video: true}   # 25 m of rock, dirt, grass at 0.3 m/s; a terrain video
  - {scenario: ../tunnel_amble.yaml, distance: 15.0, first_seed: 1001}   # m: 15 m into the mine, as far as Bruce went (paper, "Field Experiments")
  # The mine run's end (paper, "Field Experiments"): the rear-left tibia's
  # linkage breaks about 15 m in; a fault video.
  - {scenario: ../mine_broken_tibia.yaml, first_seed: 1001, video: true}
  # Lateral velocity at 0.75 Hz against 1.0 Hz: the step frequency the paper
  # found to excite a lateral resonance (paper, "Analysis", Fig. 13).
  - {scenario: ../flat_tripod.yaml, name: flat_tripod_0.75hz, step_frequency: 0.75, seeds: 10, first_seed: 1001,
     description: "Tripod gait, 0.75 Hz, 0.5 m/s commanded, 20 m on flat ground"}   # Hz
# The highest commanded speed walked stably for 20 m: the flat tripod run at
# each speed from 0.5 m/s to the top speed the command limiter allows it
# straight ahead (the joints' envelope and the workspace; `to:` sets
# another), with the step frequency from the rule f = v * duty / stride (the
# 0.25 m stride of 0.5 m/s at 1.0 Hz kept) up to the frequency that top
# speed needs, above which the stride grows instead.
sweep:
  scenario: ../flat_tripod.yaml
  from: 0.5                # m/s
  step: 0.1                # m/s
  stride: 0.25             # m
  seed: 1001               # an evaluation seed
# Leg failures struck at every phase of the gait (tools/fault_phases.py):
# not a figure of the paper, the closed loop's own, run after the rest. A
# short subset of the full sweep (docs/results/fault_phases.md, every type
# on every leg): the two types that miss the 0.5 s detection target there
# (a weakened and a locked femur) and one that does not (a limp tibia), on
# the rear-left and the front-right leg.
fault_phases:
  legs: [RL, FR]
  types: [weak, locked, limp]
  phases: 8                # fault times spread over one gait cycle
  seeds: 3
  first_seed: 1001         # evaluation seeds
