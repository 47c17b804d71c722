# Benchmarks: mpc.
