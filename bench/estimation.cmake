# Benchmarks: estimation (one EKF / UKF step of the estimation pipeline, per system).
hocbf_add_bench(bench_estimation bench_estimation.cpp)
