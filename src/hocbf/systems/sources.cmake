# Sources of the system registry (explicit list).
list(APPEND HOCBF_CORE_SOURCES
  ${HOCBF_SRC}/systems/system_registry.cpp)
