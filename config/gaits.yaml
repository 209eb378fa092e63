# The gait table. A gait is data: each leg's phase offset in the step cycle
# (cycles, [0, 1)), the duty factor (share of the cycle in stance, (0, 1)) and
# how swing splits into the liftoff, midswing and touchdown signals (shares of
# the swing, summing to 1). A leg stands while frac(phase - offset) < duty.
# Add a gait by adding an entry; every key is required. After OpenSHC's table.

gaits:
  tripod:            # two tripods, FL-MR-RL against FR-ML-RR
    duty_factor: 0.5
    offsets: {FL: 0.0, ML: 0.5, RL: 0.0, FR: 0.5, MR: 0.0, RR: 0.5}
    swing: {liftoff: 0.25, midswing: 0.5, touchdown: 0.25}
  amble:             # three diagonal pairs, a third of a cycle apart
    duty_factor: 0.6666666666666667
    offsets: {FL: 0.0, RR: 0.0, ML: 0.3333333333333333, MR: 0.3333333333333333, RL: 0.6666666666666667, FR: 0.6666666666666667}
    swing: {liftoff: 0.25, midswing: 0.5, touchdown: 0.25}
  ripple:            # a back-to-front wave on each side, the sides half a cycle apart
    duty_factor: 0.6666666666666667
    offsets: {RL: 0.0, ML: 0.3333333333333333, FL: 0.6666666666666667, RR: 0.5, MR: 0.8333333333333334, FR: 0.16666666666666666}
    swing: {liftoff: 0.25, midswing: 0.5, touchdown: 0.25}
  wave:              # one leg at a time, back to front, left then right
    duty_factor: 0.8333333333333334
    offsets: {RL: 0.0, ML: 0.16666666666666666, FL: 0.3333333333333333, RR: 0.5, MR: 0.6666666666666666, FR: 0.8333333333333334}
    swing: {liftoff: 0.25, midswing: 0.5, touchdown: 0.25}
