# Sources of the model concern (explicit list).
list(APPEND HOCBF_CORE_SOURCES
  ${HOCBF_SRC}/model/expression_system_builder.cpp)
