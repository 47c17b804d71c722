# The paper's wheeled robot (eq. 17) written as an expression system, in the
# Fig. 2 scenario (configs/paper/fig2_homrcbf.yaml): HO-MR-CBF under a
# constant 1 m position bias. It reproduces the compiled unicycle's run with
# the same sampled Lipschitz constants (--set filter.lipschitz.mode=sampled)
# to rounding: states within 1e-5, inputs within 1e-4 (docs/extending.md).
model:
  type: expression
  states:
    - {name: x, unit: m, description: position}
    - {name: y, unit: m, description: position}
    - {name: v, unit: m/s, description: speed along the heading}
    - {name: theta, unit: rad, description: heading}
  inputs:
    - {name: a, unit: m/s^2, description: acceleration}
    - {name: omega, unit: rad/s, description: turn rate}
  f: ["v*cos(theta)", "v*sin(theta)", "0", "0"]
  g: [[0, 0], [0, 0], [1, 0], [0, 1]]
  position: [x, y]
  speed: v
initial_state: {x: 0.0, y: 10.0, v: 2.5, theta: 0.0}
input_bounds: {a: [-5.0, 5.0], omega: [-1.0, 1.0]}
simulation: {duration: 12.0, control_period: 0.05}
obstacles:
  - {center: [10.0, 12.0], radius: 2.0}
sensing:
  seed: 1
  error: {type: constant_bias, bias: {x: 0.0, y: -1.0}}
controller:
  type: mpc
  goal: [20.0, 13.0]
  speed_ref: 2.5
  # The compiled unicycle's own defaults (an expression system's are 0.05 and 0.1 an input).
  weights: {effort_a: 0.05, effort_omega: 0.1, rate_a: 0.1, rate_omega: 0.5}
filter:
  type: ho-mr-cbf
  epsilon: 1.0
  class_k: {type: linear, penalty: 1.5}
  # The analytic constants are derived for the compiled systems only (docs/math.md).
  lipschitz: {mode: sampled}
