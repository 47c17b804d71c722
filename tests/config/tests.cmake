# Tests of the config concern.
hocbf_add_test(test_config config/test_scenario_reader.cpp config/test_strict_values.cpp
  config/test_yaml_document.cpp config/test_estimation_keys.cpp config/test_reader_limits.cpp)
# The expression barrier in the reader: every error's line and column (issue 23, item 2).
hocbf_add_test(test_expression_barrier_reader config/test_expression_barrier_reader.cpp)
# The README's expression scenario is the file the tests run (issue 23).
add_test(NAME docs.readme_expression_scenario
  COMMAND ${PROJECT_SOURCE_DIR}/tests/config/readme_yaml_block.sh
          ${PROJECT_SOURCE_DIR}/README.md
          ${PROJECT_SOURCE_DIR}/configs/examples/expression/unicycle.yaml)
