# The constant-speed Dubins car (src/hocbf/model/dubins_car.hpp) written as an
# expression system, in the scenario of configs/benchmarks/dubins_car.yaml
# (the CBF-CLF-Helper Dubins demo: v = 1 m/s, |omega| <= 3 rad/s, obstacle
# (5, 4) of radius 2, HOCBF with penalties [gamma0, rate] = [1, 1]), with one
# difference: the demo's go-to-goal law is written for the compiled systems
# only, so here the MPC drives to the target. The speed v is a parameter
# (--set model.parameters.v=1.2). The compiled car has no speed term for the
# MPC, so neither has this one (no `speed:`).
# tests/cli/test_cli_expression_system.cpp checks that this run matches the
# compiled car's with the same controller to 1e-2 (measured: 4e-3 in h).
model:
  type: expression
  states:
    - {name: x, unit: m, description: position}
    - {name: y, unit: m, description: position}
    - {name: theta, unit: rad, description: heading}
  inputs:
    - {name: omega, unit: rad/s, description: turn rate}
  parameters: {v: 1.0}
  f: ["v*cos(theta)", "v*sin(theta)", "0"]
  g: [[0], [0], [1]]
  position: [x, y]
initial_state: {x: 0.0, y: 5.0, theta: 0.0}
input_bounds: {omega: [-3.0, 3.0]}
simulation: {duration: 20.0, control_period: 0.02}
obstacles:
  - {center: [5.0, 4.0], radius: 2.0}
controller: {type: mpc, goal: [12.0, 0.0], speed_ref: 1.0}
filter:
  type: hocbf
  class_k: {type: linear, penalty: [1.0, 1.0]}
  # Used by bound-map and the HO-MR-CBF only: sampled, as for the compiled car.
  lipschitz: {mode: sampled}
bound_map: {x: [-1.0, 12.0, 53], y: [-2.0, 8.0, 41], theta: 0.0}
