base: ../paper/fig2_homrcbf.yaml
set:
  sensing.error: {type: random_bias, magnitude: 1.0}
  simulation.duration: 2
grid:
  filter.type: [hocbf, ho-mr-cbf]
  filter.class_k.penalty: [1.5, [1, 2]]
seed: 7
keep_trajectories: true
