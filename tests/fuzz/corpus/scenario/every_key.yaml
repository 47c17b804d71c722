model: {type: unicycle}
initial_state: {x: 1, y: 2, v: 3, theta: 0.5}
input_bounds: {a: [-4, 3], omega: [-0.5, 0.75]}
simulation: {duration: 12, control_period: 0.1, rel_tol: 1e-7, abs_tol: 1e-9, max_internal_steps: 500}
obstacles:
  - {center: [10, 12], radius: 2.5}
  - {center: [-3, 4], radius: 1}
sensing: {seed: 42, error: {type: constant_bias, bias: {x: 1, y: -0.5}}}
controller:
  type: mpc
  goal: [20, 25]
  horizon: 15
  step: 0.2
  weights: {goal: 2, terminal: 5}
  algorithm: LD_MMA
filter:
  type: ho-mr-cbf
  epsilon: 1
  class_k: {type: linear, penalty: [1.5, 2]}
  lipschitz: {mode: manual, l_sum: 3, l_g: 4}
  on_infeasible: brake
bound_map: {x: [0, 20, 50], y: [2, 22, 40], v: 10, theta: 3.14}
)");
