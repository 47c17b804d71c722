# Sources of the robust concern (explicit list).
list(APPEND HOCBF_CORE_SOURCES
  ${HOCBF_SRC}/robust/ball_samples.cpp
  ${HOCBF_SRC}/robust/lipschitz.cpp)
