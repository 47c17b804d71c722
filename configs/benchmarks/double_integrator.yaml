# The 2-D double integrator past the paper's obstacle: x = [x, y, vx, vy],
# u = [ax, ay]. The circle has relative degree 2, so the plain HOCBF applies
# (penalties p1 = p2 = 1.5, as in the paper's Fig. 1-2). No measurement error.
model: {type: double_integrator}
initial_state: {x: 0.0, y: 10.0, vx: 2.5, vy: 0.0}
input_bounds: {ax: [-5.0, 5.0], ay: [-5.0, 5.0]}
simulation: {duration: 12.0, control_period: 0.05}
obstacles:
  - {center: [10.0, 12.0], radius: 2.0}
controller: {type: mpc, goal: [20.0, 13.0], speed_ref: 2.5}
filter:
  type: hocbf
  class_k: {type: linear, penalty: 1.5}
# The error-bound map over the position, moving at the cruise speed along +x
# (the start's velocity).
bound_map: {x: [0.0, 20.0, 41], y: [2.0, 22.0, 41], vx: 2.5, vy: 0.0}
