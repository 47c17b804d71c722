# The paper's unicycle (eq. 17), exactly the Fig. 2 scenario: the HO-MR-CBF under a
# constant 1 m position bias (configs/paper/fig2_homrcbf.yaml, which the golden
# files pin; golden.bench_unicycle checks this file's run against the same
# golden/fig2.csv). Here beside the other benchmark systems so that one folder
# runs them all; only the bound_map block at the end is this file's own.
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
  type: ho-mr-cbf
  epsilon: 1.0
  class_k: {type: linear, penalty: 1.5}
# The error-bound map over the position, at the cruise speed heading +x (the
# start's speed and heading; the paper's Figs. 4 and 5 hold v = 10 m/s instead).
bound_map: {x: [0.0, 20.0, 41], y: [2.0, 22.0, 41], v: 2.5, theta: 0.0}
