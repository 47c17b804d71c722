# Benchmarks: filter.
