# Baselines on adaptive cruise control with a gap error (MR-CBF with eps = 5 m)
#
# configs/benchmarks/acc_gap_bias.yaml (CLF-QP cruise, headway barrier of
# relative degree 1, error on the gap z) with every filter type against every
# error model, 200 seeds each (docs/baselines.md). For relative degree 1,
# hocbf is the CBF and ho-mr-cbf the MR-CBF. Errors within eps = 5 m: a
# constant gap bias of 4.5 m (the estimate looks farther: the dangerous
# side), a constant bias of norm 5 with a random sign, a fresh uniform error
# in [-5, 5] each step, the worst-case error of norm 5; beyond eps: a random
# bias of norm 7.5 m. The baselines' parameters were tuned by
# scripts/tune_baselines.py on 20 seeds of another master seed.
#   scripts/study.sh baselines
base: ../../benchmarks/acc_gap_bias.yaml
set:
  filter.issf.epsilon: 3.0e-8
  filter.tissf: {eps0: 3.0e-8, beta: 0.1}
  filter.rcbf: {k1: 3.0e4, k2: 0.0}
  filter.trcbf: {k1: 1.0e5, k2: 0.0, eps0: 1.0, beta: 0.1}
grid:
  sensing.error:
    - {type: constant_bias, bias: {z: 4.5}}
    - {type: random_bias, magnitude: 5.0}
    - {type: uniform_ball, magnitude: 5.0}
    - {type: worst_case, magnitude: 5.0}
    - {type: random_bias, magnitude: 7.5}
  filter.type: [none, hocbf, ho-mr-cbf, inflated, issf, tissf, rcbf, trcbf]
seeds: 200
seed: 20240614
