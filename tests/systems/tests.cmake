# The conformance suite over every registered system, barrier kind, sensing
# model, controller and filter.
hocbf_add_test(test_systems systems/test_conformance.cpp)
# The benchmark scenarios of configs/benchmarks/: their claims on real runs,
# the conditions against the literature's closed forms, run / sweep /
# bound-map on the command line.
hocbf_add_test(test_benchmarks systems/test_benchmarks.cpp)
add_dependencies(test_benchmarks hocbf-sim)
