# Benchmarks: expression (the expression engine: parse, and f and g evaluated
# against the compiled unicycle's).
hocbf_add_bench(bench_expression bench_expression.cpp)
