# Where each controller fails (issue "Evaluation v2"): the walking command's
# speed against the height of the rocks, the paper's controller against the
# closed loop, each blind and perceptive, 20 seeds per cell (each seed also
# draws the realistic plant's masses, springs, friction and the rocks).
# `leggo campaign` runs it; the summary is a heat map of the share of runs
# that succeeded; `tools/results/publish.py tools/results/speed_rocks.yaml`
# tabulates it.
name: speed_rocks
scenario: ../rocks_10cm.yaml   # rough ground, tripod at 1.0 Hz
seeds: 20
first_seed: 1001               # evaluation seeds (CONTRIBUTING.md): docs/results/speed_rocks.md
purpose: evaluation            # evaluation seeds only: a development seed here is refused
distance: 10.0                 # m, each run's target
duration: 60.0                 # s at most: 10 m at 0.3 m/s takes 35 s
success:                       # besides walking the 10 m without a fall
  min_walked_share: 0.9        # of the commanded speed; assumed: a tenth short is still "walks the command"
  max_cross_track: 0.3         # m off the commanded path; the closed-loop issue's bound for 20 m
grid:
  speed: [0.3, 0.6, 0.9]               # m/s
  rock_height: [0.0, 0.10, 0.20]        # m, the tallest rock
  controller: [paper, closed_loop]
  variant:                             # the climbing issue: blind and perceptive side by side
    blind: {}                          # config/controller.yaml: perception off
    perceptive: {controller.perception.enabled: true}  # the plant's height_scan into the elevation map;
                                       # closed loop only: the paper's perceptive cells repeat its blind ones
