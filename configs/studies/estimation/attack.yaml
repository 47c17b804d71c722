# Estimation study (b): study (a) under the stealthy attacker of
# configs/examples/estimation_attack.yaml: a bias on the position
# measurement toward -y (the estimate looks farther from the obstacle), kept
# under the 5 % chi-squared threshold while the detector flags at 1 %, aiming
# at 1 m. The same three filters, 500 seeds each. Results: docs/estimation.md.
#   scripts/study.sh estimation -j 2
base: ../../examples/estimation_attack.yaml
grid:
  filter:
    - {type: hocbf, class_k: {type: linear, penalty: 1.5}}
    - {type: ho-mr-cbf, epsilon: {from: covariance, sigma: 3}, class_k: {type: linear, penalty: 1.5}}
    - {type: ho-mr-cbf, epsilon: 1.0, class_k: {type: linear, penalty: 1.5}}
seeds: 500
seed: 20261216
keep_trajectories: true
