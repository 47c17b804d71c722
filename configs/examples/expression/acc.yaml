# The adaptive cruise control (src/hocbf/model/adaptive_cruise.hpp; Ames et
# al., CDC 2014) written as an expression system, in the scenario of
# configs/benchmarks/acc.yaml: a follower at 20 m/s, 100 m behind a lead car
# at 14 m/s, wants 24 m/s; the CLF-QP tracks the speed, the CBF keeps the
# headway barrier h = z - T v - (v0 - v)^2 / (2 cd g) >= 0. The acc_headway
# kind reads the states v, z and the parameters lead_speed, gravity by name,
# so it applies to this system as to the compiled one. What the compiled
# system's defaults set is written out: the force box |F| <= 0.3 m g, the
# CLF-QP's input weight 2 / m^2, the MPC's weights per N^2 (1e-8) and the
# radar's gap z as the error component.
# tests/cli/test_cli_expression_system.cpp checks that this run matches the
# compiled system's (measured: the same doubles).
model:
  type: expression
  states:
    - {name: p, unit: m, description: follower position}
    - {name: v, unit: m/s, description: follower speed}
    - {name: z, unit: m, description: gap to the lead car}
  inputs:
    - {name: F, unit: N, description: wheel force}
  parameters: {mass: 1650.0, gravity: 9.81, f0: 0.1, f1: 5.0, f2: 0.25, lead_speed: 14.0}
  # v' = (F - Fr(v)) / m with Fr(v) = f0 + f1 v + f2 v^2
  f: [v, "-(f0 + f1*v + f2*v*v)/mass", "lead_speed - v"]
  g: [[0], ["1/mass"], [0]]
  speed: v
initial_state: {p: 0.0, v: 20.0, z: 100.0}
input_bounds: {F: [-4855.95, 4855.95]}  # 0.3 m g
simulation: {duration: 20.0, control_period: 0.02}
barriers:
  - {type: acc_headway, time_headway: 1.8, cd: 0.3}
controller:
  type: clf_qp
  speed_ref: 24.0
  clf_qp: {rate: 5.0, slack_weight: 2.0e-2, input_weight: 7.346189164370983e-07}  # 2 / m^2
  weights: {effort_F: 1.0e-8, rate_F: 1.0e-8}
filter:
  type: cbf
  class_k: {type: linear, penalty: 5.0}
  error_components: [z]
  # The compiled system's analytic constants for this barrier (L[Lf h] = 0,
  # L[alpha o h] = p, L[Lg h] = 0, tests/systems/test_benchmarks.cpp),
  # written by hand: an expression system has no analytic ones.
  lipschitz: {mode: manual, l_sum: 5.0, l_g: 0.0}
bound_map: {v: [10.0, 30.0, 41], z: [10.0, 110.0, 51], eps_max: 100.0}
