# The installed C++ package (docs/cpp-api.md): install into a temporary
# prefix, build examples/cpp/consumer with find_package(hocbf), run it.
# In the sanitized build the consumers are built with its compiler and its
# sanitizer flags (the archives need the sanitizers' runtime, which the
# exported targets do not carry to a consumer), so the consumer's own code is
# checked too. Not in a fuzz build (libFuzzer's instrumentation).
if(HOCBF_BUILD_FUZZ)
  return()
endif()
set(hocbf_consumer_options "")
if(HOCBF_SANITIZE)
  list(JOIN HOCBF_SANITIZER_FLAGS " " hocbf_consumer_flags)
  set(hocbf_consumer_options -DCONSUMER_CXX=${CMAKE_CXX_COMPILER} "-DCONSUMER_FLAGS=${hocbf_consumer_flags}")
endif()
add_test(NAME install.consumer
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/install_consumer
                 -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER} ${hocbf_consumer_options}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install/test_install_consumer.cmake)
set_tests_properties(install.consumer PROPERTIES LABELS install TIMEOUT 300)
