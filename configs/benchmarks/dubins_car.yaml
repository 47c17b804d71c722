# The constant-speed kinematic unicycle of the CBF-CLF-Helper Dubins demo
# (demos/run_cbf_clf_simulation_dubins_car.m): v = 1 m/s, |omega| <= 3 rad/s,
# obstacle (5, 4) of radius 2, start (0, 5) heading +x, target (12, 0),
# control period 0.02 s, 20 s. The demo's CBF, B = dh/dt + gamma0 h with
# gamma0 = 1, filtered at rate 1 (B' + B >= 0), is psi_1 of the HOCBF with
# penalties [gamma0, rate] = [1, 1] (tests/systems/test_benchmarks.cpp checks
# psi_1 against the closed form). No measurement error.
#
# The performance controller is the go-to-goal law (omega = k_heading times
# the heading error to the target); the demo uses a CLF on the heading
# instead, V = ((y - yd) cos theta - (x - xd) sin theta)^2, which is also 0
# when the car faces away from the target. At constant speed the car cannot
# stop: after reaching the target (time_to_goal) it circles close to it.
model: {type: dubins_car, speed: 1.0}
initial_state: {x: 0.0, y: 5.0, theta: 0.0}
input_bounds: {omega: [-3.0, 3.0]}
simulation: {duration: 20.0, control_period: 0.02}
obstacles:
  - {center: [5.0, 4.0], radius: 2.0}
controller: {type: go_to_goal, goal: [12.0, 0.0], k_heading: 2.0, goal_tolerance: 0.5}
filter:
  type: hocbf
  class_k: {type: linear, penalty: [1.0, 1.0]}
  # Used by bound-map only (the plain HOCBF assumes no error): no analytic
  # constants are derived for the Dubins car, so they are sampled.
  lipschitz: {mode: sampled}
# The error-bound map over the position, heading +x (the start's heading).
bound_map: {x: [-1.0, 12.0, 53], y: [-2.0, 8.0, 41], theta: 0.0}
