# The constant-speed kinematic unicycle of the CBF-CLF-Helper Dubins demo:
# v = 1 m/s, |omega| <= 3 rad/s, obstacle (5, 4) of radius 2, start (0, 5)
# heading +x, target (12, 0). The demo's CBF, B = dh/dt + gamma0 h with
# gamma0 = 1, filtered at rate 1, is psi_1 of the HOCBF with penalties
# [gamma0, rate] = [1, 1]. The go-to-goal law turns toward the target (the
# demo uses a CLF on the heading error instead).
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
