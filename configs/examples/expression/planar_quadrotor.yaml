# A planar quadrotor (x forward, z up, pitch theta) flying to a waypoint 10 m
# ahead with its pitch limited to |theta| <= 0.35 rad, under a 0.1 rad bias of
# its attitude estimate. States: position x, z, pitch theta, velocities vx,
# vz, pitch rate omega; inputs: the collective thrust T and the pitch torque
# tau:  vx' = -T sin(theta) / m,  vz' = T cos(theta) / m - g,  omega' = tau / J.
# The pitch barriers theta_max -+ theta have relative degree 2 (the torque
# reaches omega, Lg Lf h = [0, -+1/J]), so the HOCBF and the HO-MR-CBF apply.
# The estimate reads the pitch 0.1 rad short of the true one (sensing.error);
# the HO-MR-CBF with eps = 0.1 rad on theta keeps the true pitch within
# theta_max (sampled Lipschitz constants: an expression system has no
# analytic ones). In this flight the plain HOCBF (--set filter.type=hocbf)
# keeps it within too (min_h 0.11 rad): the pitch never comes within the
# bias of its limit, so this example shows a degree-2 barrier on a 6-state
# system, not the bias breaking HOCBF (the paper's Fig. 1 shows that).
model:
  type: expression
  states:
    - {name: x, unit: m, description: horizontal position}
    - {name: z, unit: m, description: altitude}
    - {name: theta, unit: rad, description: pitch (positive tilts the thrust backwards)}
    - {name: vx, unit: m/s, description: horizontal velocity}
    - {name: vz, unit: m/s, description: vertical velocity}
    - {name: omega, unit: rad/s, description: pitch rate}
  inputs:
    - {name: T, unit: N, description: collective thrust}
    - {name: tau, unit: N m, description: pitch torque}
  parameters: {m: 0.5, J: 0.01, g: 9.81}
  f: [vx, vz, omega, "0", "-g", "0"]
  g: [[0, 0], [0, 0], [0, 0], ["-sin(theta)/m", 0], ["cos(theta)/m", 0], [0, "1/J"]]
  position: [x, z]
  speed: vx
initial_state: {x: 0.0, z: 2.0, theta: 0.0, vx: 0.0, vz: 0.0, omega: 0.0}
input_bounds: {T: [0.0, 9.81], tau: [-0.2, 0.2]}
simulation: {duration: 6.0, control_period: 0.02}
barriers:
  - {type: expression, h: "theta_max - theta", parameters: {theta_max: 0.35}}
  - {type: expression, h: "theta_max + theta", parameters: {theta_max: 0.35}}
sensing:
  seed: 1
  error: {type: constant_bias, bias: {theta: -0.1}}
controller: {type: mpc, goal: [10.0, 2.0], speed_ref: 3.0}
filter:
  type: ho-mr-cbf
  epsilon: 0.1
  error_components: [theta]
  class_k: {type: linear, penalty: [4.0, 4.0]}
  lipschitz: {mode: sampled}
