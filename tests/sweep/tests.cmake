hocbf_add_test(test_sweep sweep/test_sweep_plan.cpp sweep/test_sweep_lazy_plan.cpp
  sweep/test_worker_threads.cpp)
