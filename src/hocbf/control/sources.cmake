# Sources of the control concern (explicit list).
list(APPEND HOCBF_CORE_SOURCES
  ${HOCBF_SRC}/control/go_to_goal_controller.cpp
  ${HOCBF_SRC}/control/make_performance_controller.cpp
  ${HOCBF_SRC}/control/mpc_algorithm.cpp
  ${HOCBF_SRC}/control/mpc_controller.cpp
  ${HOCBF_SRC}/control/mpc_problem.cpp)
