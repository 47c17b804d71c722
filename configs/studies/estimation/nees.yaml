# Estimation study (c): the estimators' consistency and the detector's
# false-alarm rate, 200 seeded runs of configs/examples/estimation_ekf.yaml
# (prior error drawn from the prior, position sigma 0.1 m, no attack) with
# the EKF and with the UKF: the time-averaged NEES against the chi-squared
# band and the alarms against the 1 % key (docs/estimation.md).
#   scripts/study.sh estimation -j 2
base: ../../examples/estimation_ekf.yaml
grid:
  estimator.type: [ekf, ukf]
seeds: 200
seed: 20261217
keep_trajectories: true
