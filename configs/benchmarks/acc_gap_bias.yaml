# The adaptive cruise control with a biased radar: the measured gap is 5 m
# larger than the true one. The plain CBF keeps the estimated headway barrier
# at zero and so the true one at about -5 m; the MR-CBF assuming eps = 5 m
# (an error on z only, analytic Lipschitz constants: L[Lf h] = 0,
# L[alpha(h)] = p, L[Lg h] = 0) keeps the true h >= 0. Run with
# `--set filter.type=cbf` for the unprotected filter.
model: {type: acc}
initial_state: {p: 0.0, v: 20.0, z: 100.0}
simulation: {duration: 20.0, control_period: 0.02}
barriers:
  - {type: acc_headway, time_headway: 1.8, cd: 0.3}
sensing:
  seed: 1
  error: {type: constant_bias, bias: {z: 5.0}}
controller:
  type: clf_qp
  speed_ref: 24.0
  clf_qp: {rate: 5.0, slack_weight: 2.0e-2}
filter:
  type: mr-cbf
  epsilon: 5.0
  error_components: [z]
  class_k: {type: linear, penalty: 5.0}
