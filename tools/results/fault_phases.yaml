# What docs/results/fault_phases.md is: the flat leg-failure matrix at every phase of the gait.
title: Leg failures struck at every phase of the gait
about: >-
  Every fault type on each leg of the flat leg-failure matrix (the tripod at
  1 Hz, 0.3 m/s, the closed loop on the realistic plant), struck at eight
  phases spread over one gait cycle from 6 s on, on three evaluation seeds:
  per case the detection delay's median, 95th percentile and largest, the
  runs that miss the 0.5 s target with the 95 % Wilson interval of that
  share, whether the detection named the faulted joint, the reasons named,
  and the speed retained. A weakened drive that no stance asked for more
  than it had left cannot be detected by design; such runs are counted
  apart, not as misses.
script: tools/fault_phases.py --phases 8 --seeds 1001,1002,1003
table: phases.md
seeds: 1001–1003 (evaluation seeds)
section: Per case
note: "delays over the detected runs; misses over the runs that could be detected"
