# Tests of the command line (they run the built hocbf-sim binary).
hocbf_add_test(test_cli cli/test_cli_errors.cpp)
add_dependencies(test_cli hocbf-sim)
