# Sources of the filter concern (explicit list).
list(APPEND HOCBF_CORE_SOURCES
  ${HOCBF_SRC}/filter/condition_solver.cpp
  ${HOCBF_SRC}/filter/filter_settings_check.cpp)
