# Tests of the config concern.
hocbf_add_test(test_config config/test_scenario_reader.cpp config/test_strict_values.cpp
  config/test_yaml_document.cpp config/test_estimation_keys.cpp config/test_reader_limits.cpp)
# The expression barrier in the reader: every error's line and column (issue 23, item 2).
hocbf_add_test(test_expression_barrier_reader config/test_expression_barrier_reader.cpp)
