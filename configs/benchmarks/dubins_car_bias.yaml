# The Dubins car of dubins_car.yaml with a constant position bias that hides
# the obstacle: the car passes BELOW the obstacle (its closest approach is at
# about (4.9, 1.8)), and the estimate sits 0.3 m below the true car, so it
# looks 0.3 m farther from the obstacle than the car is. The HO-MR-CBF assumes
# eps = 0.3 m; `--set filter.type=hocbf` shows the plain HOCBF colliding
# (min_distance about -0.15 m, docs/benchmarks.md).
#
# Why this bias, not 0.5 m above the car (this file's first version): a bias
# toward the obstacle makes the estimate look nearer, so the plain HOCBF is
# only more careful and never collides (min_distance +0.57 m). Why 0.3 m, not
# 0.5 m: the car starts heading almost at the obstacle's centre, where
# Lg psi_1 = 2 v ((y - yo) cos theta - (x - xo) sin theta) is small (2 v 0.5 =
# 1 at the estimate (0, 4.5)); with eps = 0.5 the robust term eps L[Lg psi_1]
# |omega| (L about 2 v, times the sampling's safety factor) is as large as
# |Lg psi_1 omega| itself, no turn rate raises the margin, the filter is
# infeasible from the first step and the car drives straight in. Biases of
# 0.2 to 0.45 m (eps equal to the bias) all give the expected pair: the
# HOCBF collides, the HO-MR-CBF does not.
#
# No analytic Lipschitz constants are derived for this pair, so they are
# sampled over the eps-ball (an estimate, not a bound: docs/filters.md).
model: {type: dubins_car, speed: 1.0}
initial_state: {x: 0.0, y: 5.0, theta: 0.0}
input_bounds: {omega: [-3.0, 3.0]}
simulation: {duration: 20.0, control_period: 0.02}
obstacles:
  - {center: [5.0, 4.0], radius: 2.0}
sensing:
  seed: 1
  error: {type: constant_bias, bias: {x: 0.0, y: -0.3}}
controller: {type: go_to_goal, goal: [12.0, 0.0], k_heading: 2.0, goal_tolerance: 0.5}
filter:
  type: ho-mr-cbf
  epsilon: 0.3
  class_k: {type: linear, penalty: [1.0, 1.0]}
  lipschitz: {mode: sampled}
# The error-bound map over the position, heading +x (the start's heading).
bound_map: {x: [-1.0, 12.0, 53], y: [-2.0, 8.0, 41], theta: 0.0}
