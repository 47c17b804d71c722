# Tests of the barrier concern.
hocbf_add_test(test_barrier barrier/test_derivative_chain.cpp barrier/test_relative_degree.cpp
  barrier/test_multi_dual.cpp barrier/test_relative_degree_cap.cpp)
# Its own program: the time-varying chain (moving obstacles, issue 23).
hocbf_add_test(test_time_varying_chain barrier/test_time_varying_chain.cpp)
# The expression barrier kind (issue 23, item 2).
hocbf_add_test(test_expression_barrier barrier/test_expression_barrier.cpp)
