initial_state: {x: 0, y: 8, v: 1, theta: 0.2}
obstacles:
  - {center: [10, 12], radius: 2}
  - {center: [15, 5], radius: 1.5}
sensing: {seed: 7, error: {type: worst_case, magnitude: 0.5}}
controller: {type: go_to_goal, goal: [20, 10], k_speed: 1.5, k_heading: 3}
filter:
  type: ho-mr-cbf
  epsilon: 0.5
  allow_unsafe_start: true
  error_components: [0, 1, 3]
  class_k: {type: power, penalty: [1, 2], exponent: 2}
  lipschitz: {mode: sampled, samples: 8, safety_factor: 1.5}
  tolerance: 1e-8
  max_iterations: 50
