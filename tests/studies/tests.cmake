# A small version of the random_bias study (configs/studies/), run through the CLI.
# Label `study`: the slowest test of the suite (40 closed-loop runs through the CLI);
# scripts/test.sh --sanitize leaves this label out to keep CI within minutes.
add_executable(test_studies studies/test_study_random_bias.cpp)
target_link_libraries(test_studies PRIVATE hocbf::core GTest::gtest GTest::gtest_main)
target_compile_definitions(test_studies PRIVATE
  HOCBF_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  HOCBF_CLI="$<TARGET_FILE:hocbf-sim>")
gtest_discover_tests(test_studies DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 LABELS study)
add_dependencies(test_studies hocbf-sim)
