# A barrier written as an expression, no C++: an elliptical obstacle of
# centre (cx, cy) and semi-axes a, b, h = ((x - cx)/a)^2 + ((y - cy)/b)^2 - 1,
# over the unicycle's state names (x, y, v, theta), with its own parameters
# (overridable: --set barriers.0.parameters.b=2). h may also use t (time) and
# pi; the chain's derivatives come from automatic differentiation through the
# compiled expression (docs/extending.md, "Expression barriers").
model: {type: unicycle}
initial_state: {x: 0.0, y: 12.0, v: 2.0, theta: 0.0}
input_bounds: {a: [-5.0, 5.0], omega: [-1.0, 1.0]}
simulation: {duration: 12.0, control_period: 0.05}
obstacles: []
barriers:
  - type: expression
    h: ((x - cx)/a)^2 + ((y - cy)/b)^2 - 1
    parameters: {cx: 10.0, cy: 12.5, a: 3.0, b: 1.5}
controller: {type: mpc, goal: [20.0, 12.0], speed_ref: 2.0}
filter:
  type: hocbf
  class_k: {type: linear, penalty: 1.5}
