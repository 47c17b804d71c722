# The Dubins-car benchmark (configs/benchmarks/dubins_car.yaml) with its
# position (sigma 0.05 m) and heading (sigma 0.02 rad, every second step)
# measured, an EKF (or --set estimator.type=ukf) in the loop and the HOCBF on
# the estimate (docs/estimation.md).
model: {type: dubins_car, speed: 1.0}
initial_state: {x: 0.0, y: 5.0, theta: 0.0}
input_bounds: {omega: [-3.0, 3.0]}
simulation: {duration: 20.0, control_period: 0.02}
obstacles:
  - {center: [5.0, 4.0], radius: 2.0}
sensing:
  measurements:
    - {type: position, noise_std: 0.05}
    - {type: heading, noise_std: 0.02, every: 2}
estimator:
  type: ekf
  initial_std: {x: 0.05, y: 0.05, theta: 0.02}
controller: {type: go_to_goal, goal: [12.0, 0.0], k_heading: 2.0, goal_tolerance: 0.5}
filter:
  type: hocbf
  class_k: {type: linear, penalty: [1.0, 1.0]}
  lipschitz: {mode: sampled}
