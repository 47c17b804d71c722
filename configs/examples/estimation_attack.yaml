# The stealthy attacker the paper is written against (docs/estimation.md):
# the Fig. 2 set-up with the position measured (sigma 0.1 m) and an EKF in
# the loop, and an attacker on the position channel that adds a bias toward
# -y (the estimate then looks farther from the obstacle than the robot is),
# growing as fast as the chi-squared detector allows: each step the
# detector's statistic is kept under the threshold of a 5 % false-alarm
# rate (the detector flags at 1 %), up to 1 m. The HO-MR-CBF takes its eps
# from the EKF's covariance, which the attack does not inflate.
#   hocbf-sim run configs/examples/estimation_attack.yaml
model: {type: unicycle}
initial_state: {x: 0.0, y: 10.0, v: 2.5, theta: 0.0}
input_bounds: {a: [-5.0, 5.0], omega: [-1.0, 1.0]}
simulation: {duration: 12.0, control_period: 0.05}
obstacles:
  - {center: [10.0, 12.0], radius: 2.0}
sensing:
  seed: 1
  measurements:
    - {type: position, noise_std: 0.1}
  attack: {measurement: 0, direction: [0.0, -1.0], magnitude: 1.0, false_alarm_rate: 0.05}
estimator:
  type: ekf
  initial_std: {x: 0.1, y: 0.1, v: 0.1, theta: 0.05}
  draw_initial_error: true
  false_alarm_rate: 0.01
controller: {type: mpc, goal: [20.0, 13.0], speed_ref: 2.5}
filter:
  type: ho-mr-cbf
  epsilon: {from: covariance, sigma: 3}
  class_k: {type: linear, penalty: 1.5}
