# Figs. 1 and 2 around their scenario: start height, obstacle radius and bias
# direction moved a little, for both filters (54 runs). The claims of Figs. 1
# and 2 must hold on all of them (docs/paper-reproduction.md).
# Run: hocbf-sim sweep configs/paper/neighbours_sweep.yaml -o out/neighbours
base: fig2_homrcbf.yaml
grid:
  filter.type: [hocbf, ho-mr-cbf]
  initial_state.y: [9.7, 10.0, 10.3]
  obstacles.0.radius: [1.8, 2.0, 2.2]
  sensing.error.bias: [{x: 0.0, y: -1.0}, {x: 0.2588, y: -0.9659}, {x: -0.2588, y: -0.9659}]
seeds: 1
seed: 1
