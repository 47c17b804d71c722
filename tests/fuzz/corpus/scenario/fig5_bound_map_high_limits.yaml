# Fig. 5 of the paper: Fig. 4a (v = 10 m/s, theta = 0) with larger input
# limits, |a| <= 10 m/s^2 and |omega| <= 2 rad/s (the paper does not say
# how much larger; docs/paper-reproduction.md). Otherwise as Fig. 4a:
# linear class-K with p = 1.5, analytic Lipschitz constants.
# The map's extent is not given in the paper: a 20 m square around the obstacle.
model: {type: unicycle}
initial_state: {x: 0.0, y: 0.0, v: 10.0, theta: 0.0}
input_bounds: {a: [-10.0, 10.0], omega: [-2.0, 2.0]}
obstacles:
  - {center: [10.0, 12.0], radius: 2.0}
filter:
  type: ho-mr-cbf
  epsilon: 1.0
  class_k: {type: linear, penalty: 1.5}
  lipschitz: {mode: analytic}
bound_map:
  x: [0.0, 20.0, 201]
  y: [2.0, 22.0, 201]
  v: 10.0
  theta: 0.0
  eps_max: 10.0
  eps_tolerance: 1.0e-6
