# Tests of the sim concern.
hocbf_add_test(test_sim sim/test_cvode_integrator.cpp sim/test_cvode_roots.cpp
  sim/test_cvode_grazing.cpp sim/test_cvode_barrier_kinds.cpp sim/test_timing_histogram.cpp)
# Own executable: it interposes malloc to count heap allocations.
hocbf_add_test(test_sim_no_allocation sim/test_no_allocation.cpp)
# Its own program: it replaces the global operator new.
hocbf_add_test(test_closed_loop_alloc sim/test_closed_loop_allocation.cpp)
# Its own program too (operator new replaced): streaming rows allocates nothing per step.
hocbf_add_test(test_streaming_alloc sim/test_streaming_allocation.cpp)
# Scenarios from text (sim::load_scenario_text).
hocbf_add_test(test_scenario_loading sim/test_scenario_loading.cpp)
# Its own program: moving obstacles end to end through hocbf-sim (issue 23).
hocbf_add_test(test_moving_obstacle sim/test_moving_obstacle.cpp)
add_dependencies(test_moving_obstacle hocbf-sim)
if(TARGET hocbf_python)
  add_dependencies(test_moving_obstacle hocbf_python)
endif()
