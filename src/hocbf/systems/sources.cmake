# Sources of the system registry (explicit list).
list(APPEND HOCBF_CORE_SOURCES
  ${HOCBF_SRC}/systems/system_registry.cpp
  ${HOCBF_SRC}/systems/padded_components.cpp
  ${HOCBF_SRC}/systems/expression_entry_4x1.cpp
  ${HOCBF_SRC}/systems/expression_entry_4x2.cpp
  ${HOCBF_SRC}/systems/expression_entry_4x3.cpp
  ${HOCBF_SRC}/systems/expression_entry_4x4.cpp
  ${HOCBF_SRC}/systems/expression_entry_8x1.cpp
  ${HOCBF_SRC}/systems/expression_entry_8x2.cpp
  ${HOCBF_SRC}/systems/expression_entry_8x3.cpp
  ${HOCBF_SRC}/systems/expression_entry_8x4.cpp
  ${HOCBF_SRC}/systems/expression_entry_12x1.cpp
  ${HOCBF_SRC}/systems/expression_entry_12x2.cpp
  ${HOCBF_SRC}/systems/expression_entry_12x3.cpp
  ${HOCBF_SRC}/systems/expression_entry_12x4.cpp)
