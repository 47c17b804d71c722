# Tests of the control concern.
hocbf_add_test(test_control
  control/test_rk4.cpp
  control/test_mpc_problem.cpp
  control/test_mpc_controller.cpp
  control/test_mpc_closed_loop.cpp
  control/test_performance_controller.cpp
  control/test_box_qp.cpp
  control/test_box_ddp.cpp
  control/test_unread_states.cpp)
# The same optimum on recorded problems (a few seconds: tight reference solves).
hocbf_add_test(test_mpc_optimum control/test_mpc_optimum.cpp)
# Its own program: it replaces the global operator new.
hocbf_add_test(test_control_alloc control/test_mpc_alloc.cpp)
