# Sources of the sensing concern (explicit list).
list(APPEND HOCBF_CORE_SOURCES
  ${HOCBF_SRC}/sensing/random.cpp
  ${HOCBF_SRC}/sensing/sensing_model.cpp
  ${HOCBF_SRC}/sensing/worst_case.cpp)
