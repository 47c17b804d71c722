# Benchmarks: filter.
hocbf_add_bench(bench_filter bench_filter.cpp)
