base: fig2_homrcbf.yaml
grid:
  filter.epsilno: [1]
  obstacles.0.radius: []
set: {filter.type: cbf, initial_state.x: .nan}
seeds: 0
seed: -1
keep_trajectories: maybe
colour: blue
