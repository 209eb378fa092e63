# What docs/results/top_speed.md is: what stops the closed loop short of the
# paper's kinematic 1.4 m/s, the limiter's figure and the walk's.
title: What sets the closed loop's top speed
about: >-
  The command limiter's walkable top speed for the tripod (`leggo model`:
  the same workspace and joint-speed envelope the limiter uses, with the
  swing's lift included) for the shipped controller file and with one
  value changed at a time. The stride alone would allow the kinematic top
  speed; what the limiter allows is set by the swing's lift, which has to
  happen within a swing that shortens as the step frequency rises: a lower
  swing raises the figure most, the margins little. Then the 20 m flat walk
  at 1.4 m/s commanded, with the shipped swing height and a lower one. The
  lower swing does not carry over to the walk: at the step frequency its
  figure asks for, the lifting foot still carries its load for a while after
  liftoff (the drives' force lags), is held back by friction while its
  command rises and turns forward, and the stumble reflex takes that for a
  blocked foot: its raised retries and the steps it believes found make the
  limiter cap the walk far lower. The shipped swing meets the same false
  stumbles, fewer. Without the reflex the lower swing walks near the
  commanded speed, but its coxa passes the envelope: the foot held at
  liftoff catches up on its command in midswing, faster than the swing
  asks. Development seeds: a diagnosis, not an acceptance figure
  (docs/design/locomotion-engine.md, "Top speed").
script: tools/results/top_speed.py --seeds 1,2
table: table.md
seeds: "1, 2 (development seeds: a diagnosis)"
section: Limits and walks
note: "realistic plant; `leggo model` for the first table, `leggo run` for the second"
