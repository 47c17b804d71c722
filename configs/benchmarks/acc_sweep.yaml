# The adaptive cruise control under a gap bias: the plain CBF against the
# MR-CBF (eps = 5 m, analytic constants), for a radar that reads the gap 0,
# 2.5 or 5 m long. 6 runs of 20 s (1000 steps each, under a second together).
# Expected (docs/benchmarks.md): the CBF's min_h is about minus the bias (it
# keeps the estimated barrier at 0), the MR-CBF's stays >= 0 for every bias
# up to its eps.
# Run: hocbf-sim sweep configs/benchmarks/acc_sweep.yaml -o out/acc_sweep
base: acc_gap_bias.yaml
grid:
  filter.type: [cbf, mr-cbf]
  sensing.error.bias.z: [0.0, 2.5, 5.0]
seeds: 1
seed: 1
keep_trajectories: false
