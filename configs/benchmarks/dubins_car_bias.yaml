# The Dubins car of dubins_car.yaml with a 0.5 m position bias toward the
# obstacle's side (the estimate sits 0.5 m above the true car), against the
# HO-MR-CBF assuming eps = 0.5 m. No analytic Lipschitz constants are derived
# for this pair, so they are sampled over the eps-ball (an estimate, not a
# bound: docs/filters.md).
model: {type: dubins_car, speed: 1.0}
initial_state: {x: 0.0, y: 5.0, theta: 0.0}
input_bounds: {omega: [-3.0, 3.0]}
simulation: {duration: 20.0, control_period: 0.02}
obstacles:
  - {center: [5.0, 4.0], radius: 2.0}
sensing:
  seed: 1
  error: {type: constant_bias, bias: {x: 0.0, y: 0.5}}
controller: {type: go_to_goal, goal: [12.0, 0.0], k_heading: 2.0, goal_tolerance: 0.5}
filter:
  type: ho-mr-cbf
  epsilon: 0.5
  class_k: {type: linear, penalty: [1.0, 1.0]}
  lipschitz: {mode: sampled}
