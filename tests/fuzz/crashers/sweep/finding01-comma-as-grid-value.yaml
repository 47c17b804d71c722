base: x.yaml
grid:
  filter.epsilon: [","]
