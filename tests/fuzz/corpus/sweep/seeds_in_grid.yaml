base: fig2_homrcbf.yaml
grid:
  sensing.seed: [1, 2]
  obstacles.0.radius: [1.5]
seeds: 2
