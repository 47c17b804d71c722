# The double integrator under the paper's Fig. 2 error: the estimated
# position is 1 m below the true one. The HO-MR-CBF assumes eps = 1 m with the
# analytic Lipschitz constants of docs/math.md (the double integrator's), so
# neither the true point mass nor the error set around its estimate enters
# the obstacle; `--set filter.type=hocbf` shows the plain HOCBF colliding.
model: {type: double_integrator}
initial_state: {x: 0.0, y: 10.0, vx: 2.5, vy: 0.0}
input_bounds: {ax: [-5.0, 5.0], ay: [-5.0, 5.0]}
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
# The error-bound map over the position, moving at the cruise speed along +x
# (the start's velocity).
bound_map: {x: [0.0, 20.0, 41], y: [2.0, 22.0, 41], vx: 2.5, vy: 0.0}
