# The Fig. 2 unicycle located by range and bearing to two landmarks and a
# compass (heading), no position fix, with a UKF-friendly prior
# (docs/estimation.md). The HO-MR-CBF takes its eps from the covariance.
#   hocbf-sim run configs/examples/estimation_landmarks.yaml
#   hocbf-sim run configs/examples/estimation_landmarks.yaml --set estimator.type=ukf
model: {type: unicycle}
initial_state: {x: 0.0, y: 10.0, v: 2.5, theta: 0.0}
simulation: {duration: 12.0, control_period: 0.05}
obstacles:
  - {center: [10.0, 12.0], radius: 2.0}
sensing:
  seed: 3
  measurements:
    - {type: range_bearing, landmarks: [[0.0, 0.0], [20.0, 20.0]], noise_std: [0.1, 0.01]}
    - {type: heading, noise_std: 0.02, every: 2}
estimator:
  type: ekf
  initial_std: {x: 0.2, y: 0.2, v: 0.1, theta: 0.05}
  draw_initial_error: true
controller: {type: mpc, goal: [20.0, 13.0], speed_ref: 2.5}
filter:
  type: ho-mr-cbf
  epsilon: {from: covariance, sigma: 3}
  class_k: {type: linear, penalty: 1.5}
