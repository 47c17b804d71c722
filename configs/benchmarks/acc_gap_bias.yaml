# The adaptive cruise control with a biased radar: the measured gap is 5 m
# larger than the true one. The plain CBF keeps the estimated headway barrier
# at zero and so the true one at about -5 m; the MR-CBF assuming eps = 5 m
# (an error on z only, analytic Lipschitz constants: L[Lf h] = 0,
# L[alpha(h)] = p, L[Lg h] = 0) keeps the true h >= 0. Run with
# `--set filter.type=cbf` for the unprotected filter. Since h is z plus a
# function of v, the estimate's h is the true one plus the bias exactly, and
# the MR-CBF margin Lf h + Lg h F + p (h(x_hat) - eps) with eps = bias is the
# true-state CBF condition: this run matches acc.yaml's to round-off.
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
# The error-bound map over speed and gap (the position p does not enter h):
# empty where h < 0. With L[Lg h] = 0 both bounds have closed forms (the
# largest eps with max_F margin >= 0 is h + (Lf h + max_F Lg h F) / p, and
# with this symmetric force box Proposition 2's is half of it), so they grow
# with the gap:
# eps_max = 100 m covers the grid.
bound_map: {v: [10.0, 30.0, 41], z: [10.0, 110.0, 51], eps_max: 100.0}
