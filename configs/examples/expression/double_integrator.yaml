# The 2-D double integrator (src/hocbf/model/double_integrator.hpp) written as
# an expression system, in the scenario of configs/benchmarks/double_integrator.yaml:
# the point mass passes the paper's obstacle under the plain HOCBF
# (p1 = p2 = 1.5), no measurement error. The speed the MPC tracks is the
# compiled system's |(vx, vy)|, smoothed at rest (eta) so that its derivative
# stays finite there. Set the bias of double_integrator_bias.yaml with
#   --set filter.type=ho-mr-cbf --set filter.epsilon=1
#   --set 'sensing.error={type: constant_bias, bias: {x: 0, y: -1}}'
# tests/cli/test_cli_expression_system.cpp checks that the first run matches
# the compiled system's (with sampled Lipschitz constants) to 1e-3.
model:
  type: expression
  states:
    - {name: x, unit: m, description: position}
    - {name: y, unit: m, description: position}
    - {name: vx, unit: m/s, description: velocity}
    - {name: vy, unit: m/s, description: velocity}
  inputs:
    - {name: ax, unit: m/s^2, description: acceleration}
    - {name: ay, unit: m/s^2, description: acceleration}
  parameters: {eta: 1.0e-3}
  f: [vx, vy, "0", "0"]
  g: [[0, 0], [0, 0], [1, 0], [0, 1]]
  position: [x, y]
  speed: "sqrt(vx*vx + vy*vy + eta*eta) - eta"
initial_state: {x: 0.0, y: 10.0, vx: 2.5, vy: 0.0}
input_bounds: {ax: [-5.0, 5.0], ay: [-5.0, 5.0]}
simulation: {duration: 12.0, control_period: 0.05}
obstacles:
  - {center: [10.0, 12.0], radius: 2.0}
# (The MPC's weights are the compiled system's defaults, 0.05 and 0.1 an input.)
controller: {type: mpc, goal: [20.0, 13.0], speed_ref: 2.5}
filter:
  type: hocbf
  class_k: {type: linear, penalty: 1.5}
  # The analytic constants (for the HO-MR-CBF and bound-map) are derived for
  # the compiled systems only (docs/math.md): an expression system samples them.
  lipschitz: {mode: sampled}
bound_map: {x: [0.0, 20.0, 41], y: [2.0, 22.0, 41], vx: 2.5, vy: 0.0}
