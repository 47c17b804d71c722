# Study (d), OUTSIDE THE GUARANTEE: constant bias of norm 1.5 m, eps = 1
#
# A random constant bias of norm 1.5 m while the HO-MR-CBF still assumes
# eps = 1 m. The paper promises nothing here; the study shows how far the
# guarantee's margin stretches. The report states no expectation for
# ho-mr-cbf (it prints what happened, as INFO) and still expects collisions
# for the plain HOCBF. Results: docs/studies.md.
#   scripts/study.sh beyond_eps
base: ../paper/fig2_homrcbf.yaml
set:
  sensing.error: {type: random_bias, magnitude: 1.5}
grid:
  filter.type: [hocbf, ho-mr-cbf]
seeds: 500
seed: 20240604
