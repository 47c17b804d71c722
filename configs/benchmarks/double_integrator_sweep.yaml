# The double integrator under the 1 m position bias of
# double_integrator_bias.yaml: the plain HOCBF against the HO-MR-CBF
# (eps = 1 m, analytic constants) for three penalties p1 = p2 = p.
# 6 runs of 12 s with the MPC (about 0.3 s each).
# Expected (docs/benchmarks.md): the HOCBF collides, the HO-MR-CBF never does.
# Run: hocbf-sim sweep configs/benchmarks/double_integrator_sweep.yaml -o out/double_integrator_sweep
base: double_integrator_bias.yaml
grid:
  filter.type: [hocbf, ho-mr-cbf]
  filter.class_k.penalty: [1.0, 1.5, 2.0]
seeds: 1
seed: 1
keep_trajectories: false
