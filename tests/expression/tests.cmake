# Tests of the expression engine (src/hocbf/expression/). One program; its
# allocation test replaces the global operator new (support/counting_new.hpp),
# which only counts, so the program's other tests are unaffected.
hocbf_add_test(test_expression expression/test_parser.cpp expression/test_functions.cpp
  expression/test_random_expressions.cpp expression/test_expression_allocation.cpp)
