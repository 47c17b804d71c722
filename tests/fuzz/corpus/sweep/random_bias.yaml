# Study (a): constant bias of norm 1 m, random direction per run (within eps = 1)
#
# The paper's Fig. 2 set-up (start, goal, obstacle, MPC, p = 1.5, the
# HO-MR-CBF assuming eps = 1) with the constant 1 m bias replaced by a
# constant bias of norm 1 m in a direction drawn once per run from the run's
# seed. The error is within the eps = 1 the HO-MR-CBF assumes.
# filter.epsilon is ignored by the plain HOCBF. Results: docs/studies.md.
#   scripts/study.sh random_bias
base: ../paper/fig2_homrcbf.yaml
set:
  sensing.error: {type: random_bias, magnitude: 1.0}
grid:
  filter.type: [hocbf, ho-mr-cbf]
seeds: 500
seed: 20240601
