# Sources of the config concern (explicit list).
list(APPEND HOCBF_CORE_SOURCES
  ${HOCBF_SRC}/config/scenario.cpp
  ${HOCBF_SRC}/config/yaml_document.cpp
  ${HOCBF_SRC}/config/scenario_reader.cpp)
