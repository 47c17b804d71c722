# Benchmarks: loop.
hocbf_add_bench(bench_integrator bench_loop.cpp)
