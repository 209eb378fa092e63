# docs/results/mine_tunnel.md: the 100 m mine tunnel walked by path with
# the SLAM's poses at 2 Hz, both filters, the closed loop. Evaluation seeds
# 1001-1010. `tools/results/publish.py tools/results/mine_tunnel.yaml` runs it.
name: mine_tunnel
seeds: 10
first_seed: 1001
purpose: evaluation   # evaluation seeds only: a development seed here is refused
grid:
  scenario: [../../mine_tunnel_100m.yaml]
  controller: [closed_loop]
  estimator: [linear_kf, invariant_ekf]
