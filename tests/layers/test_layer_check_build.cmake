# A wrong-way include is a build error: a copy of the project (library, app,
# tools; no tests, benchmarks or Python module) is configured; building the layer check
# passes; with filter/ including config/ the build of the filter layer fails
# naming the file and line, before any of its sources compile; without it the
# check passes again.
#   cmake -DHOCBF_SOURCE_DIR=<repo> -DWORK=<scratch> -DGENERATOR=<gen> -DCXX=<compiler>
#         -P test_layer_check_build.cmake
cmake_minimum_required(VERSION 3.18)
include(${CMAKE_CURRENT_LIST_DIR}/plant.cmake)

set(project "${WORK}/project")
set(build "${WORK}/build")
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${project}")
file(COPY "${HOCBF_SOURCE_DIR}/CMakeLists.txt" "${HOCBF_SOURCE_DIR}/cmake" "${HOCBF_SOURCE_DIR}/src"
          "${HOCBF_SOURCE_DIR}/apps" "${HOCBF_SOURCE_DIR}/tools"
     DESTINATION "${project}")

function(step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  set(rc "${rc}" PARENT_SCOPE)
  set(out "${out}" PARENT_SCOPE)
  message(STATUS "${what}: exit ${rc}")
endfunction()

step("configure" ${CMAKE_COMMAND} -S "${project}" -B "${build}" -G "${GENERATOR}"
     -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=${CXX}
     -DHOCBF_BUILD_TESTS=OFF -DHOCBF_BUILD_BENCH=OFF -DHOCBF_BUILD_PYTHON=OFF)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring the copy failed:\n${out}")
endif()

step("layer check, tree as it is" ${CMAKE_COMMAND} --build "${build}" --target hocbf_layer_check)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the layer check failed on the unchanged tree:\n${out}")
endif()

set(planted "${project}/src/hocbf/filter/filter_settings.hpp")
file(READ "${planted}" original)
# The kernel stamps files from a coarse clock (a few milliseconds a tick): a
# file written in the tick the check's stamp was touched has the stamp's
# mtime, ninja then takes the stamp as up to date and the filter layer
# compiles without the check (seen once in a full ctest run). A second later,
# the planted file is newer whatever the tick.
execute_process(COMMAND ${CMAKE_COMMAND} -E sleep 1)
plant_line("${planted}" 3 "#include \"hocbf/config/scenario.hpp\"")
step("build hocbf_filter with filter/ including config/"
     ${CMAKE_COMMAND} --build "${build}" --target hocbf_filter)
set(expected "${planted}:4: error: #include \"hocbf/config/scenario.hpp\": layer 'filter' may not include layer 'scenario'")
string(FIND "${out}" "${expected}" at)
if(rc EQUAL 0)
  message(FATAL_ERROR "the build passed with a wrong-way include:\n${out}")
elseif(at EQUAL -1)
  message(FATAL_ERROR "the build failed without the message '${expected}':\n${out}")
endif()
file(GLOB_RECURSE objects "${build}/src/*.o")
if(objects)
  message(FATAL_ERROR "the build compiled before the check failed: ${objects}")
endif()

file(WRITE "${planted}" "${original}")
step("layer check after the include is removed" ${CMAKE_COMMAND} --build "${build}" --target hocbf_layer_check)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the layer check failed after the include was removed:\n${out}")
endif()
file(REMOVE_RECURSE "${WORK}")
