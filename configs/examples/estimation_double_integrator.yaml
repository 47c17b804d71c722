# The double-integrator benchmark (configs/benchmarks/double_integrator.yaml)
# with its position measured (sigma 0.05 m) and an EKF (or --set
# estimator.type=ukf) estimating position and velocity; HO-MR-CBF with eps
# from the covariance (docs/estimation.md).
model: {type: double_integrator}
initial_state: {x: 0.0, y: 10.0, vx: 2.5, vy: 0.0}
input_bounds: {ax: [-5.0, 5.0], ay: [-5.0, 5.0]}
simulation: {duration: 12.0, control_period: 0.05}
obstacles:
  - {center: [10.0, 12.0], radius: 2.0}
sensing:
  measurements:
    - {type: position, noise_std: 0.05}
estimator:
  type: ekf
  initial_std: {x: 0.05, y: 0.05, vx: 0.1, vy: 0.1}
controller: {type: mpc, goal: [20.0, 13.0], speed_ref: 2.5}
filter:
  type: ho-mr-cbf
  epsilon: {from: covariance, sigma: 3}
  class_k: {type: linear, penalty: 1.5}
  lipschitz: {mode: sampled}
