# Sources of the filter concern (explicit list).
list(APPEND HOCBF_CORE_SOURCES
  ${HOCBF_SRC}/filter/interval_solutions.cpp
  ${HOCBF_SRC}/filter/margin_geometry.cpp
  ${HOCBF_SRC}/filter/exact_projection.cpp
  ${HOCBF_SRC}/filter/nlopt_programs.cpp
  ${HOCBF_SRC}/filter/condition_solver.cpp
  ${HOCBF_SRC}/filter/projection_cascade.cpp
  ${HOCBF_SRC}/filter/filter_settings_check.cpp)
