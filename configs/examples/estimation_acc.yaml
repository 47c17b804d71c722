# The ACC benchmark (configs/benchmarks/acc.yaml) with the radar's gap
# (sigma 0.5 m) and the speedometer (sigma 0.1 m/s) measured and an EKF (or
# --set estimator.type=ukf) in the loop; the MR-CBF takes eps on the gap from
# the covariance (docs/estimation.md).
model: {type: acc, mass: 1650.0, gravity: 9.81, f0: 0.1, f1: 5.0, f2: 0.25, lead_speed: 14.0}
initial_state: {p: 0.0, v: 20.0, z: 100.0}
simulation: {duration: 20.0, control_period: 0.02}
barriers:
  - {type: acc_headway, time_headway: 1.8, cd: 0.3}
sensing:
  measurements:
    - {type: gap, noise_std: 0.5}
    - {type: speed, noise_std: 0.1}
estimator:
  type: ekf
  initial_std: {p: 1.0, v: 0.1, z: 0.5}
controller:
  type: clf_qp
  speed_ref: 24.0
  clf_qp: {rate: 5.0, slack_weight: 2.0e-2}
filter:
  type: mr-cbf
  epsilon: {from: covariance, sigma: 3}
  class_k: {type: linear, penalty: 5.0}
