# Sources of the analysis concern (explicit list).
list(APPEND HOCBF_CORE_SOURCES
  ${HOCBF_SRC}/analysis/error_bounds.cpp
  ${HOCBF_SRC}/analysis/bound_map.cpp)
