# Study (b): the Fig. 2 set-up with the adversarial error: each step the
# position error of norm 1 m that makes the estimate look farthest from the
# nearest obstacle. Within the eps = 1 the HO-MR-CBF assumes. The error is
# deterministic, so the 500 replicates differ only by their (unused) seed:
# they check determinism as much as safety.
#   scripts/study.sh worst_case
base: ../paper/fig2_homrcbf.yaml
set:
  sensing.error: {type: worst_case, magnitude: 1.0}
grid:
  filter.type: [hocbf, ho-mr-cbf]
seeds: 500
seed: 20240602
