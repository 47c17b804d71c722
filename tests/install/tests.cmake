# The installed C++ package (docs/cpp-api.md): install into a temporary
# prefix, build examples/cpp/consumer with find_package(hocbf), run it.
# Not in a sanitizer or fuzz build: their archives need the sanitizers'
# runtime, which the exported targets do not carry to a consumer.
if(HOCBF_SANITIZE OR HOCBF_BUILD_FUZZ)
  return()
endif()
add_test(NAME install.consumer
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/install_consumer
                 -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install/test_install_consumer.cmake)
set_tests_properties(install.consumer PROPERTIES LABELS install TIMEOUT 300)
