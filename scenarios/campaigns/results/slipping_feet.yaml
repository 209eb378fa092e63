# docs/results/slipping_feet.md: whose heading the estimators keep, the
# gyro's or the stance feet's, where feet slip (friction 0.3, the stairs)
# and over 200 m. Both filters, the closed loop. Evaluation seeds 1001-1010.
# `tools/results/publish.py tools/results/slipping_feet.yaml` runs it.
name: slipping_feet
seeds: 10
first_seed: 1001
purpose: evaluation   # evaluation seeds only: a development seed here is refused
grid:
  scenario: [../../slippery_flat.yaml, ../../stairs_10cm.yaml, ../../soak_200m.yaml]
  variant:
    gyro_heading: {}                                                  # config/controller.yaml
    feet_heading: {controller.state_estimator.feet_correct_heading: true}  # the stance feet may turn it, as before
  controller: [closed_loop]
  estimator: [linear_kf, invariant_ekf]
