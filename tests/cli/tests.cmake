# Tests of the command line (they run the built hocbf-sim binary).
hocbf_add_test(test_cli cli/test_cli_errors.cpp cli/test_cli_run.cpp cli/test_cli_sweep.cpp
  cli/test_cli_inputs.cpp cli/test_cli_memory.cpp cli/test_cli_signals.cpp
  cli/test_cli_outputs.cpp cli/test_cli_hostile_input.cpp cli/test_cli_threads.cpp
  cli/test_cli_limits.cpp)
add_dependencies(test_cli hocbf-sim)

# LD_PRELOAD shim that kills a command at its N-th rename (the commit tests).
add_library(hocbf_kill_at_rename MODULE support/kill_at_rename.cpp)
target_link_libraries(hocbf_kill_at_rename PRIVATE ${CMAKE_DL_LIBS})
add_dependencies(test_cli hocbf_kill_at_rename)
# LD_PRELOAD shim whose pthread_create fails from its N-th call on (A21's tests).
add_library(hocbf_fail_thread_start MODULE support/fail_thread_start.cpp)
target_link_libraries(hocbf_fail_thread_start PRIVATE ${CMAKE_DL_LIBS})
add_dependencies(test_cli hocbf_fail_thread_start)
target_compile_definitions(test_cli PRIVATE
  HOCBF_KILL_AT_RENAME="$<TARGET_FILE:hocbf_kill_at_rename>"
  HOCBF_FAIL_THREAD_START="$<TARGET_FILE:hocbf_fail_thread_start>")

# The expression barrier end to end (issue 23, item 2): its own program.
hocbf_add_test(test_cli_expression_barrier cli/test_cli_expression_barrier.cpp)
add_dependencies(test_cli_expression_barrier hocbf-sim hocbf-csv-compare)
target_compile_definitions(test_cli_expression_barrier PRIVATE
  HOCBF_CSV_COMPARE="$<TARGET_FILE:hocbf-csv-compare>")

# Expression systems end to end (issue 23, item 1): its own program.
hocbf_add_test(test_cli_expression_system cli/test_cli_expression_system.cpp)
add_dependencies(test_cli_expression_system hocbf-sim hocbf-csv-compare)
target_compile_definitions(test_cli_expression_system PRIVATE
  HOCBF_CSV_COMPARE="$<TARGET_FILE:hocbf-csv-compare>")

# Bad expression systems (issue 23, item 7): one line at the key, the column
# inside the expression, exit 2 and nothing written.
hocbf_add_test(test_cli_expression_errors cli/test_cli_expression_errors.cpp)
add_dependencies(test_cli_expression_errors hocbf-sim)
