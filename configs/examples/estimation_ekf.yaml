# The paper's Fig. 2 set-up with a real estimator in the loop
# (docs/estimation.md): the position is measured with Gaussian noise of
# sigma 0.1 m at every control step, an EKF estimates the whole state from
# it (speed and heading included), the chi-squared detector watches its
# innovations, and the HO-MR-CBF takes eps = 3 sqrt(lambda_max) of the
# position block of the EKF's covariance at every step.
#   hocbf-sim run configs/examples/estimation_ekf.yaml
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
