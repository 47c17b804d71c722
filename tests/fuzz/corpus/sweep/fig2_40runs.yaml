# Not a study: the sweep docs/performance.md times for the -j 1 / -j 2
# throughput: the paper's Fig. 2 scenario as it is (HO-MR-CBF, constant 1 m
# bias), 40 replicates (identical runs: the error is deterministic).
#   build/bin/hocbf-sim sweep configs/studies/throughput/fig2_40runs.yaml -j 1 -o out/throughput-j1
base: ../../paper/fig2_homrcbf.yaml
seeds: 40
