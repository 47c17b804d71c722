# Benchmarks: loop.
