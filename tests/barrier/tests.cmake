# Tests of the barrier concern.
hocbf_add_test(test_barrier barrier/test_derivative_chain.cpp barrier/test_relative_degree.cpp
  barrier/test_multi_dual.cpp barrier/test_relative_degree_cap.cpp)
# Its own program: the time-varying chain (moving obstacles, issue 23).
hocbf_add_test(test_time_varying_chain barrier/test_time_varying_chain.cpp)
