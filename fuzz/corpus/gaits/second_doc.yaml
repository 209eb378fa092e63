gaits:
  mine:
    duty_factor: 0.75
    offsets: {FL: 0.0, ML: 0.25, RL: 0.5, FR: 0.5, MR: 0.75, RR: 0.0}
    swing: {liftoff: 0.25, midswing: 0.5, touchdown: 0.25}
---
x: 1
