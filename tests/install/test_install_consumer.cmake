# ctest install.consumer: `cmake --install` into a fresh prefix, then the
# consumer example (examples/cpp/consumer/) configured with
# find_package(hocbf REQUIRED) against that prefix only, built and run; its
# min_distance must be the one `hocbf-sim run` writes for the same scenario.
# Also: every #include "hocbf/..." of an installed header is installed, and
# implementation headers are not.
#   cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK=... [-DLAUNCHER=ccache] -P test_install_consumer.cmake
foreach(var BUILD_DIR SOURCE_DIR WORK)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "test_install_consumer.cmake: -D${var}= missing")
  endif()
endforeach()
file(REMOVE_RECURSE ${WORK})
set(prefix ${WORK}/prefix)

function(run_step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${what} failed (${status}):\n${out}\n${err}")
  endif()
  set(step_output "${out}" PARENT_SCOPE)
endfunction()

run_step("cmake --install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})

# The installed headers are closed under their includes.
file(GLOB_RECURSE installed RELATIVE ${prefix}/include ${prefix}/include/hocbf/*)
list(LENGTH installed count)
foreach(header IN LISTS installed)
  file(STRINGS ${prefix}/include/${header} includes REGEX "^[ \t]*#[ \t]*include[ \t]+\"hocbf/")
  foreach(line IN LISTS includes)
    string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]+\"([^\"]+)\".*$" "\\1" included "${line}")
    if(NOT EXISTS ${prefix}/include/${included})
      message(FATAL_ERROR "installed ${header} includes ${included}, which is not installed")
    endif()
  endforeach()
endforeach()
foreach(implementation hocbf/config/scenario_reader.hpp hocbf/filter/condition_solver.hpp
        hocbf/sweep/sweep_plan.hpp hocbf/io/output_folder.hpp)
  if(EXISTS ${prefix}/include/${implementation})
    message(FATAL_ERROR "${implementation} is an implementation header, yet installed")
  endif()
endforeach()
foreach(file bin/hocbf-sim lib/cmake/hocbf/hocbfConfig.cmake
        lib/cmake/hocbf/hocbfConfigVersion.cmake lib/cmake/hocbf/hocbfTargets.cmake)
  if(NOT EXISTS ${prefix}/${file})
    message(FATAL_ERROR "${file} is not installed")
  endif()
endforeach()

# The consumer, against the prefix only. No build type: no optimisation
# flags, the fastest compile of its one file.
set(launcher "")
if(LAUNCHER)
  set(launcher -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER})
endif()
run_step("configuring examples/cpp/consumer" ${CMAKE_COMMAND} -S ${SOURCE_DIR}/examples/cpp/consumer
         -B ${WORK}/consumer -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE= ${launcher})
run_step("building examples/cpp/consumer" ${CMAKE_COMMAND} --build ${WORK}/consumer)

set(scenario ${SOURCE_DIR}/configs/paper/fig2_homrcbf.yaml)
run_step("run_scenario" ${WORK}/consumer/run_scenario ${scenario} simulation.duration=3)
set(consumer "${step_output}")
run_step("hocbf-sim run" ${prefix}/bin/hocbf-sim run ${scenario} --set simulation.duration=3
         -o ${WORK}/cli -q)
file(STRINGS ${WORK}/cli/summary.yaml min_distance REGEX "^min_distance: ")
string(REPLACE "min_distance: " "" min_distance "${min_distance}")
set(expected "steps 60 rows 60 min_distance ${min_distance} collided 0\n")
if(NOT consumer STREQUAL expected)
  message(FATAL_ERROR "run_scenario printed '${consumer}', expected '${expected}'")
endif()
# A bad scenario: the library's one-line message, exit 2.
execute_process(COMMAND ${WORK}/consumer/run_scenario ${scenario} filter.epsilno=1
                RESULT_VARIABLE status ERROR_VARIABLE err)
if(NOT status EQUAL 2 OR NOT err MATCHES "^--set:1:16: filter.epsilno: unknown key")
  message(FATAL_ERROR "a bad override gave exit ${status} and '${err}'")
endif()
message(STATUS "installed ${count} headers; the consumer built against ${prefix} printed: ${consumer}")
file(REMOVE_RECURSE ${WORK})
