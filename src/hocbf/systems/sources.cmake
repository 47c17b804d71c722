# Sources of the system registry (explicit list).
list(APPEND HOCBF_CORE_SOURCES
  ${HOCBF_SRC}/systems/system_registry.cpp
  ${HOCBF_SRC}/systems/padded_components.cpp
  ${HOCBF_SRC}/systems/expression_entries_04.cpp
  ${HOCBF_SRC}/systems/expression_entries_08.cpp
  ${HOCBF_SRC}/systems/expression_entries_12.cpp)
