base: fig2_homrcbf.yaml
set:
  obstacles: [{center: [5, 6], radius: 1}]
  controller: {type: go_to_goal, goal: [20, 10]}
  filter.lipschitz: {mode: manual, l_sum: 2, l_g: 1}
