# Tests of the filter concern.
hocbf_add_test(test_filter
  filter/test_filter_correctness.cpp
  filter/test_safety_filter.cpp
  filter/switchable_counting_new.cpp
  filter/test_validate_filter.cpp
  filter/test_error_bounds.cpp
  filter/test_bisection_ends.cpp
  filter/test_validate_large_numbers.cpp
  filter/test_condition_solver.cpp
  filter/test_exact_projection.cpp
  filter/test_baseline_filters.cpp
  filter/test_threshold_search.cpp
  filter/test_bound_map_preissue.cpp)
# Its own program: it replaces the global operator new.
hocbf_add_test(test_filter_alloc filter/test_condition_solver_alloc.cpp)
