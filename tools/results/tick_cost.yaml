# What docs/results/tick_cost.md is: the control tick's cost on the machine that ran it.
title: What a control tick costs
about: >-
  The closed loop's whole six-leg tick (Locomotion Engine, Tip Controller,
  contact detector, state estimator, body feedback, leg health) on a
  kinematic plant walking the tripod at 0.5 m/s, and the pieces it is made
  of. The budget at 800 Hz is 1250 µs. Timings depend on the machine and
  its load (see the machine line); the allocation count does not: a tick
  allocates nothing. Then the centroidal model predictive controller's
  solve (not yet in the tick: the running gait that will use it is to
  come), with its median and 99th percentile, alone and with a simulation
  running on the same cores.
script: tools/results/tick_cost.py
table: table.md
jobs: 1                # benchmarks run one at a time
seeds: none (no simulation)
section: Timings
note: "Release build; medians over the ticks or Google Benchmark's iterations"
