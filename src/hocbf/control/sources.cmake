# Sources of the control concern (explicit list).
list(APPEND HOCBF_CORE_SOURCES
  ${HOCBF_SRC}/control/box_ddp.cpp
  ${HOCBF_SRC}/control/go_to_goal_law.cpp
  ${HOCBF_SRC}/control/mpc_algorithm.cpp)
