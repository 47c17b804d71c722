# Tests of the command line (they run the built hocbf-sim binary).
hocbf_add_test(test_cli cli/test_cli_errors.cpp cli/test_cli_run.cpp cli/test_cli_sweep.cpp
               cli/test_cli_hostile_input.cpp)
add_dependencies(test_cli hocbf-sim)
