# Benchmarks: bound map (one cell: eps_prop2 + eps_feasible).
hocbf_add_bench(bench_bound_map bench_bound_map.cpp)
