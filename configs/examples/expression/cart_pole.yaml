# A cart-pole whose pole must stay within +-theta_max of upright while the
# cart is pushed to a cruise speed. States: cart position x, cart speed xd,
# pole angle theta (from upright), its rate thetad; input: the force F on the
# cart. Point mass m at length l on a cart of mass M (Lagrange's equations,
# solved for the accelerations):
#   xd'     = (F + m sin(theta) (l thetad^2 - g cos(theta))) / (M + m sin(theta)^2)
#   thetad' = ((M + m) g sin(theta) - cos(theta) (F + m l thetad^2 sin(theta)))
#             / (l (M + m sin(theta)^2)),
# affine in F. The CLF-QP drives the cart's speed xd to 1.5 m/s and knows
# nothing of the pole: accelerating the cart tips the pole backwards. Two
# barriers, theta_max - theta >= 0 and theta_max + theta >= 0, keep
# |theta| <= theta_max = 0.3 rad. Each has relative degree 2 (F reaches
# thetad, with Lg Lf h = -+cos(theta) / (l (M + m sin(theta)^2)), never 0
# for |theta| < pi/2), so the HOCBF applies (penalties 2, 2); one barrier
# theta_max^2 - theta^2 would do as well away from theta = 0, where its
# Lg Lf h = -2 theta g_4 vanishes. With --set filter.type=none the pole falls.
model:
  type: expression
  states:
    - {name: x, unit: m, description: cart position}
    - {name: xd, unit: m/s, description: cart speed}
    - {name: theta, unit: rad, description: pole angle from upright}
    - {name: thetad, unit: rad/s, description: pole angular rate}
  inputs:
    - {name: F, unit: N, description: force on the cart}
  parameters: {M: 1.0, m: 0.2, l: 0.5, g: 9.81}
  f:
    - xd
    - "m*sin(theta)*(l*thetad^2 - g*cos(theta))/(M + m*sin(theta)^2)"
    - thetad
    - "((M + m)*g*sin(theta) - m*l*thetad^2*sin(theta)*cos(theta))/(l*(M + m*sin(theta)^2))"
  g: [[0], ["1/(M + m*sin(theta)^2)"], [0], ["-cos(theta)/(l*(M + m*sin(theta)^2))"]]
  speed: xd
initial_state: {x: 0.0, xd: 0.0, theta: 0.05, thetad: 0.0}
input_bounds: {F: [-30.0, 30.0]}
simulation: {duration: 6.0, control_period: 0.01}
barriers:
  - {type: expression, h: "theta_max - theta", parameters: {theta_max: 0.3}}
  - {type: expression, h: "theta_max + theta", parameters: {theta_max: 0.3}}
controller:
  type: clf_qp
  speed_ref: 1.5
  clf_qp: {rate: 2.0}
filter:
  type: hocbf
  class_k: {type: linear, penalty: [2.0, 2.0]}
  lipschitz: {mode: sampled}
