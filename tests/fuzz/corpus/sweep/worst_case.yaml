# Study (b): worst-case error of norm 1 m each step (within eps = 1)
#
# The Fig. 2 set-up with the adversarial error: each step the position error
# of norm 1 m that makes the estimate look farthest from the nearest
# obstacle. Within the eps = 1 the HO-MR-CBF assumes. The error does not use
# the seed, so the 500 replicates are one run repeated (a determinism check
# as much as a safety one). Results: docs/studies.md.
#   scripts/study.sh worst_case
base: ../paper/fig2_homrcbf.yaml
set:
  sensing.error: {type: worst_case, magnitude: 1.0}
grid:
  filter.type: [hocbf, ho-mr-cbf]
seeds: 500
seed: 20240602
