# Fig. 4b of the paper: as Fig. 4a but heading theta = pi (moving left,
# towards the obstacle from its right). Upper bounds on the measurement error
# for which the HO-MR-CBF problem stays feasible. Paper limits
# |a| <= 5 m/s^2, |omega| <= 1 rad/s; linear class-K with p = 1.5.
# The map's extent is not given in the paper: a 20 m square around the obstacle.
model: {type: unicycle}
initial_state: {x: 0.0, y: 0.0, v: 10.0, theta: 0.0}
input_bounds: {a: [-5.0, 5.0], omega: [-1.0, 1.0]}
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
  theta: 3.141592653589793
  eps_max: 10.0
  eps_tolerance: 1.0e-6
