# The paper's unicycle under its Fig. 2 bias (unicycle.yaml): the plain HOCBF
# against the HO-MR-CBF (eps = 1 m, analytic constants) for three penalties
# p1 = p2 = p. 6 runs of 12 s with the MPC (about 0.25 s each).
# Expected (docs/benchmarks.md): the HO-MR-CBF never collides; the HOCBF does
# at p = 1.5 (the paper's Fig. 1) and 2 (at p = 1 it passes 0.24 m clear).
# Run: hocbf-sim sweep configs/benchmarks/unicycle_sweep.yaml -o out/unicycle_sweep
base: unicycle.yaml
grid:
  filter.type: [hocbf, ho-mr-cbf]
  filter.class_k.penalty: [1.0, 1.5, 2.0]
seeds: 1
seed: 1
keep_trajectories: false
