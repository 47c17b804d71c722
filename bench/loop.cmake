# Benchmarks: loop (the integrator over one control period, one closed-loop step).
hocbf_add_bench(bench_loop bench_loop.cpp)
