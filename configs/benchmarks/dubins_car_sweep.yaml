# The Dubins car under the 0.3 m position bias of dubins_car_bias.yaml: the
# plain HOCBF against the HO-MR-CBF (eps = 0.3 m, sampled constants) for
# three rates of the demo's CBF, penalties [gamma0, rate] = [1, 0.5], [1, 1],
# [1, 2]. 6 runs of 20 s (1000 steps each, about a second together).
# Expected (docs/benchmarks.md): the HO-MR-CBF never collides; the HOCBF does
# at rates 1 and 2 (at rate 0.5 it is careful enough to stay 0.4 m clear).
# Run: hocbf-sim sweep configs/benchmarks/dubins_car_sweep.yaml -o out/dubins_car_sweep
base: dubins_car_bias.yaml
grid:
  filter.type: [hocbf, ho-mr-cbf]
  filter.class_k.penalty: [[1.0, 0.5], [1.0, 1.0], [1.0, 2.0]]
seeds: 1
seed: 1
keep_trajectories: false
