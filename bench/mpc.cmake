# Benchmarks: mpc.
hocbf_add_bench(bench_mpc bench_mpc.cpp)
