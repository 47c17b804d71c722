# A robot driving east at 2 m/s while an obstacle crosses its path heading
# north at 1.5 m/s: the obstacle's centre is c(t) = center + velocity t, so the
# barrier h(x, t) = |p - c(t)|^2 - D^2 depends on time and the HOCBF chain
# carries dh/dt (docs/math.md, "Time-varying barriers"). With the plain HOCBF
# and no sensing error the true clearance to the moving circle never goes
# negative; try --set filter.type=none to see the collision.
model: {type: unicycle}
initial_state: {x: 0.0, y: 0.0, v: 2.0, theta: 0.0}
input_bounds: {a: [-5.0, 5.0], omega: [-1.0, 1.0]}
simulation: {duration: 12.0, control_period: 0.05}
obstacles:
  - {center: [10.0, -6.0], radius: 1.5, velocity: [0.0, 1.5]}
controller: {type: mpc, goal: [20.0, 0.0], speed_ref: 2.0}
filter:
  type: hocbf
  class_k: {type: linear, penalty: 1.5}
