# Estimation study (a): the paper's Fig. 2 set-up with the position measured
# (sigma 0.1 m), an EKF in the loop, the chi-squared detector at 1 %
# (configs/examples/estimation_ekf.yaml), Gaussian noise only. Three filters
# on the EKF's estimate: the plain HOCBF, the HO-MR-CBF with eps = 3
# sqrt(lambda_max) of the EKF's position covariance at each step, and the
# HO-MR-CBF with the paper's fixed eps = 1 m. 500 seeds each (the noise, the
# prior's error). Results: docs/estimation.md.
#   scripts/study.sh estimation -j 2
base: ../../examples/estimation_ekf.yaml
grid:
  filter:
    - {type: hocbf, class_k: {type: linear, penalty: 1.5}}
    - {type: ho-mr-cbf, epsilon: {from: covariance, sigma: 3}, class_k: {type: linear, penalty: 1.5}}
    - {type: ho-mr-cbf, epsilon: 1.0, class_k: {type: linear, penalty: 1.5}}
seeds: 500
seed: 20261215
keep_trajectories: true
