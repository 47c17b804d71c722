include(GoogleTest)

# The allocation-counting tests replace malloc or operator new, which the
# sanitizers own; under them those tests skip and say why.
if(HOCBF_SANITIZE)
  add_compile_definitions(HOCBF_UNDER_SANITIZER)
endif()

# One GoogleTest program per concern; each folder's tests.cmake calls this.
function(hocbf_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE hocbf::core GTest::gtest GTest::gtest_main)
  # A program's files compile as one translation unit: each included gtest,
  # Eigen and the library's templated filters, models and MPC, and
  # instantiated the same templates again (docs/testing.md, "The build's
  # time"). File-local names must therefore differ between a program's files.
  set_target_properties(${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
  # The test programs are compiled at -O1 (the library and hocbf-sim keep the
  # build type's flags): they instantiate the templated models, MPC and
  # filters again, and at -O3 compiling them was half of the suite's 10
  # minutes. x86-64 without -march has no FMA contraction, so the doubles do
  # not depend on the level (the bit-for-bit tests check that).
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND NOT HOCBF_SANITIZE)
    target_compile_options(${name} PRIVATE -O1)
  endif()
  target_compile_definitions(${name} PRIVATE
    HOCBF_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    HOCBF_CLI="$<TARGET_FILE:hocbf-sim>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

foreach(concern expression model barrier robust sensing control filter systems sim config io sweep cli regression studies slurm layers python install)
  include(${CMAKE_CURRENT_SOURCE_DIR}/${concern}/tests.cmake)
endforeach()
