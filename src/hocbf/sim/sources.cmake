# Sources of the sim concern (explicit list).
list(APPEND HOCBF_CORE_SOURCES
  ${HOCBF_SRC}/sim/cvode_integrator.cpp
  ${HOCBF_SRC}/sim/closed_loop.cpp
  ${HOCBF_SRC}/sim/scenario_loading.cpp)
