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
  target_compile_definitions(${name} PRIVATE
    HOCBF_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    HOCBF_CLI="$<TARGET_FILE:hocbf-sim>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

foreach(concern model barrier robust sensing control filter systems sim config io sweep cli regression studies slurm layers)
  include(${CMAKE_CURRENT_SOURCE_DIR}/${concern}/tests.cmake)
endforeach()
