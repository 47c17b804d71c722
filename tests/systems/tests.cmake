# The conformance suite over every registered system, barrier kind, sensing
# model, controller and filter.
hocbf_add_test(test_systems systems/test_conformance.cpp)
# The benchmark scenarios of configs/benchmarks/: their claims on real runs,
# the conditions against the literature's closed forms, run / sweep /
# bound-map on the command line.
hocbf_add_test(test_benchmarks systems/test_benchmarks.cpp)
add_dependencies(test_benchmarks hocbf-sim)
# Expression systems (issue 23): the compiled systems' expression twins
# against the compiled runs, the examples' claims, and the conformance checks
# over expression systems (the examples and random smooth systems).
hocbf_add_test(test_expression_systems systems/test_expression_system_runs.cpp
  systems/test_expression_conformance.cpp)
add_dependencies(test_expression_systems hocbf-sim)
