# The kinematic bicycle (rear-axle reference point, wheelbase L) before the
# paper's obstacle, in control-affine form. The bicycle's steering angle delta
# turns the heading at theta' = v tan(delta) / L: if delta were an input, the
# dynamics would be x' = f(x, u) with u inside tan, not f(x) + g(x) u, and the
# CBF condition Lf h + Lg h u >= -alpha(h) would no longer be linear in u (no
# QP, no closed-form projection, no MR-CBF bound: every filter here rests on
# the affine form). So delta is a STATE, and the input is its rate
# (delta' = steer_rate, the steering actuator's speed), which enters affinely;
# the acceleration a drives the speed v. The obstacle's circle has relative
# degree 2 through a (Lg Lf h = 2 (p - c) . (cos theta, sin theta)); the
# steering rate reaches it one derivative later, so the HOCBF can act through
# the brake only: the MPC (which does not know the obstacle) steers at it, and
# the filter stops the car in front of it, safe (min_h about 7e-5 m^2) but
# short of the goal. A barrier on a point ahead of the car along its heading
# brings the steering into the second derivative.
model:
  type: expression
  states:
    - {name: x, unit: m, description: rear axle position}
    - {name: y, unit: m, description: rear axle position}
    - {name: theta, unit: rad, description: heading}
    - {name: v, unit: m/s, description: speed}
    - {name: delta, unit: rad, description: steering angle}
  inputs:
    - {name: a, unit: m/s^2, description: acceleration}
    - {name: steer_rate, unit: rad/s, description: steering rate}
  parameters: {L: 2.5}
  f: ["v*cos(theta)", "v*sin(theta)", "v*tan(delta)/L", "0", "0"]
  g: [[0, 0], [0, 0], [0, 0], [1, 0], [0, 1]]
  position: [x, y]
  speed: v
initial_state: {x: 0.0, y: 10.0, theta: 0.0, v: 2.5, delta: 0.0}
input_bounds: {a: [-5.0, 5.0], steer_rate: [-0.5, 0.5]}
simulation: {duration: 12.0, control_period: 0.05}
obstacles:
  - {center: [10.0, 12.0], radius: 2.0}
controller: {type: mpc, goal: [20.0, 13.0], speed_ref: 2.5}
filter:
  type: hocbf
  class_k: {type: linear, penalty: 1.5}
  lipschitz: {mode: sampled}
