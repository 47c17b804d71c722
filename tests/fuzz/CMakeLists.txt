# The fuzz targets of tests/fuzz/ (docs/testing.md). Each target's entry point
# LLVMFuzzerTestOneInput is built twice:
#  - with HOCBF_BUILD_FUZZ (clang, scripts/fuzz.sh): fuzz_TARGET, a libFuzzer
#    program;
#  - with the tests (any compiler): replay_TARGET, which feeds it every file
#    of corpus/TARGET and crashers/TARGET, registered with ctest as
#    fuzz_replay.TARGET, so the committed corpus and every past finding are
#    rerun by the normal suite and, under the sanitizers, by --sanitize.
foreach(target scenario sweep states expression)
  set(entry ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_${target}.cpp)
  if(HOCBF_BUILD_FUZZ)
    add_executable(fuzz_${target} ${entry})
    target_link_libraries(fuzz_${target} PRIVATE hocbf::core)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    target_compile_definitions(fuzz_${target} PRIVATE HOCBF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  endif()
  if(HOCBF_BUILD_TESTS)
    add_executable(replay_${target} ${entry} ${CMAKE_CURRENT_SOURCE_DIR}/replay_main.cpp)
    target_link_libraries(replay_${target} PRIVATE hocbf::core)
    target_compile_definitions(replay_${target} PRIVATE HOCBF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    add_test(NAME fuzz_replay.${target}
             COMMAND replay_${target} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target}
                     ${CMAKE_CURRENT_SOURCE_DIR}/crashers/${target})
    set_tests_properties(fuzz_replay.${target} PROPERTIES LABELS fuzz TIMEOUT 300)
  endif()
endforeach()
