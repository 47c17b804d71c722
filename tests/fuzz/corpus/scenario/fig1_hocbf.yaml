# Fig. 1 of the paper: the plain HOCBF under a constant 1 m position bias.
# The filter sees only the biased estimate, so the estimate stays outside the
# obstacle while the true robot enters it. Choices where the paper is silent
# (start, goal, radius, speed, MPC weights) are explained in docs/paper-reproduction.md.
model: {type: unicycle}
initial_state: {x: 0.0, y: 10.0, v: 2.5, theta: 0.0}
input_bounds: {a: [-5.0, 5.0], omega: [-1.0, 1.0]}
simulation: {duration: 12.0, control_period: 0.05}
obstacles:
  - {center: [10.0, 12.0], radius: 2.0}
sensing:
  seed: 1
  error: {type: constant_bias, bias: {x: 0.0, y: -1.0}}
controller: {type: mpc, goal: [20.0, 13.0], speed_ref: 2.5}
filter:
  type: hocbf
  class_k: {type: linear, penalty: 1.5}
