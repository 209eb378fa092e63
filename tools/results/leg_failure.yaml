# What docs/results/leg_failure.md is: the leg-failure matrix on evaluation seed 1001.
title: The leg-failure matrix, closed loop, realistic plant
about: >-
  Every fault type on each leg, on flat ground and the qualification
  course, struck 6 s into the walk (tools/fault_matrix.py): the leg-health
  monitor's detection delay and the speed retained after the fault as a
  share of before. Targets: detected within 0.5 s, no fall, at least 50 %
  of the speed for at least 10 m, at most 10 cm/m heading deviation.
  Evaluation seed 1001; one fault time per case (the fault's phase in the
  gait is not varied here).
script: tools/fault_matrix.py --seed 1001
table: matrix.md
seeds: 1001 (evaluation seed)
exit_ok: [0, 1]
section: The matrix
note: "each cell: detection delay / speed retained (✗: misses a target)"
