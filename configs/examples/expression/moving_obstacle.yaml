# A point mass (the double integrator, written as an expression system)
# driving east at 2 m/s while an obstacle crosses its path heading north at
# 1.5 m/s: the obstacle's centre is c(t) = center + velocity t, so its
# barrier h(x, t) = |p - c(t)|^2 - D^2 depends on time and the HOCBF chain
# carries dh/dt (docs/math.md, "Time-varying barriers"), as for a compiled
# system (configs/examples/moving_obstacle.yaml is the unicycle's). With the
# plain HOCBF and no sensing error the true clearance to the moving circle
# never goes negative (min_h of the summary, from the accurate h at each
# step and the collision events); --set filter.type=none collides
# (tests/cli/test_cli_expression_system.cpp checks both).
model:
  type: expression
  states: [x, y, vx, vy]
  inputs: [ax, ay]
  f: [vx, vy, "0", "0"]
  g: [[0, 0], [0, 0], [1, 0], [0, 1]]
  position: [x, y]
  speed: "sqrt(vx^2 + vy^2 + 1e-6) - 1e-3"
initial_state: {x: 0.0, y: 0.0, vx: 2.0, vy: 0.0}
input_bounds: {ax: [-5.0, 5.0], ay: [-5.0, 5.0]}
simulation: {duration: 12.0, control_period: 0.05}
obstacles:
  - {center: [10.0, -6.0], radius: 1.5, velocity: [0.0, 1.5]}
controller: {type: mpc, goal: [20.0, 0.0], speed_ref: 2.0}
filter:
  type: hocbf
  class_k: {type: linear, penalty: 1.5}
  lipschitz: {mode: sampled}
