# Two obstacles on the way to the goal, a 0.5 m bias pointing away from the
# first one, and the HO-MR-CBF assuming eps = 0.5 m: one barrier (one
# constraint) per obstacle. Try --set filter.type=hocbf to compare.
model: {type: unicycle}
initial_state: {x: 0.0, y: 0.0, v: 2.0, theta: 0.5}
input_bounds: {a: [-5.0, 5.0], omega: [-1.0, 1.0]}
simulation: {duration: 15.0, control_period: 0.05}
obstacles:
  - {center: [7.0, 4.0], radius: 1.5}
  - {center: [14.0, 9.0], radius: 2.0}
sensing:
  seed: 7
  error: {type: constant_bias, bias: {x: 0.3, y: -0.4}}
controller: {type: mpc, goal: [20.0, 12.0], speed_ref: 2.0}
filter:
  type: ho-mr-cbf
  epsilon: 0.5
  class_k: {type: linear, penalty: 1.5}
