# The layer check (cmake/check_layers.cmake, docs/architecture.md "Layers"):
# the script refuses includes planted against the layers in a copy of the
# tree, and a build of a copy of the project fails on one.
add_test(NAME layer_check_rejects_wrong_way_includes
  COMMAND ${CMAKE_COMMAND} -DHOCBF_SOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/layer_check_script
          -P ${CMAKE_CURRENT_SOURCE_DIR}/layers/test_layer_check.cmake)
add_test(NAME layer_check_fails_the_build
  COMMAND ${CMAKE_COMMAND} -DHOCBF_SOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/layer_check_build
          -DGENERATOR=${CMAKE_GENERATOR} -DCXX=${CMAKE_CXX_COMPILER}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/layers/test_layer_check_build.cmake)
set_tests_properties(layer_check_fails_the_build PROPERTIES TIMEOUT 300)
