# Fig. 3 of the paper: the HO-MR-CBF run of Fig. 2 over several penalties
# (p1 = p2 = p). p = 0.5 is left out: there the start itself is not robustly
# inside S_1 (psi_1(x0) = 0, so a state within eps of it may be outside), which
# `hocbf-sim validate --set filter.class_k.penalty=0.5` reports.
# Run: hocbf-sim sweep configs/paper/fig3_penalty_sweep.yaml -o out/fig3
base: fig2_homrcbf.yaml
grid:
  filter.class_k.penalty: [0.75, 1.0, 1.5, 2.0, 3.0, 5.0]
seeds: 1
seed: 1
keep_trajectories: true
