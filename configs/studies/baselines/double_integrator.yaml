# Baselines on the double integrator (the Fig. 2 obstacle, HO-MR-CBF with eps = 1 m)
#
# Every filter type against every error model, 200 seeds each
# (docs/baselines.md). Errors within eps = 1: a constant bias of norm 0.9 m
# (fixed direction, the seed does not matter: 200 repeats), a constant bias
# of norm 1 in a random direction, a fresh uniform error in the 1 m disk each
# step, the worst-case error of norm 1; beyond eps: a random bias of norm
# 1.5 m. `none` is the unfiltered run the conservativeness is measured
# against. The baselines' parameters were tuned by scripts/tune_baselines.py
# on 20 seeds of another master seed (docs/baselines.md, "Tuning").
#   scripts/study.sh baselines
base: ../../benchmarks/double_integrator_bias.yaml
set:
  filter.issf.epsilon: 3.0
  filter.tissf: {eps0: 3.0, beta: 0.1}
  filter.rcbf: {k1: 3.0, k2: 0.0}
  filter.trcbf: {k1: 3.0, k2: 0.0, eps0: 1.0, beta: 0.1}
grid:
  sensing.error:
    - {type: constant_bias, bias: {x: 0.0, y: -0.9}}
    - {type: random_bias, magnitude: 1.0}
    - {type: uniform_ball, magnitude: 1.0}
    - {type: worst_case, magnitude: 1.0}
    - {type: random_bias, magnitude: 1.5}
  filter.type: [none, hocbf, ho-mr-cbf, inflated, issf, tissf, rcbf, trcbf]
seeds: 200
seed: 20240613
