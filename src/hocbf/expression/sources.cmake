# Sources of the expression concern (explicit list).
list(APPEND HOCBF_CORE_SOURCES
  ${HOCBF_SRC}/expression/parser.cpp)
