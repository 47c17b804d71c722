# Study (c): uniform noise in the 1 m disk, fresh each step (within eps = 1)
#
# The Fig. 2 set-up with noise: a fresh position error each step, uniform in
# the disk of radius 1 m (within the eps = 1 the HO-MR-CBF assumes).
# Results (and why the plain HOCBF does not collide here): docs/studies.md.
#   scripts/study.sh uniform_ball
base: ../paper/fig2_homrcbf.yaml
set:
  sensing.error: {type: uniform_ball, magnitude: 1.0}
grid:
  filter.type: [hocbf, ho-mr-cbf]
seeds: 500
seed: 20240603
