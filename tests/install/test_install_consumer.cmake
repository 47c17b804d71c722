# ctest install.consumer: `cmake --install` into a fresh prefix, then the
# consumer example (examples/cpp/consumer/) configured with
# find_package(hocbf REQUIRED) against that prefix only, built and run; its
# min_distance must be the one `hocbf-sim run` writes for the same scenario.
# The consumer is built twice: with no flags of its own, and with
# -march=native -O2, which makes Eigen's default alignment of fixed-size
# objects differ from the library's SSE2 one (32 or 64 bytes against 16) on a
# machine with AVX: the installed targets' EIGEN_MAX_*ALIGN_BYTES definitions
# must make both sides agree (docs/cpp-api.md, "Compiler flags").
# Also: every #include "hocbf/..." of an installed header is installed, and
# implementation headers are not.
#   cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK=... [-DLAUNCHER=ccache]
#         [-DCONSUMER_CXX=clang++-14 -DCONSUMER_FLAGS="-fsanitize=..."] -P test_install_consumer.cmake
# CONSUMER_CXX and CONSUMER_FLAGS: the compiler and the flags (compile and
# link) every consumer build uses in addition to its own; the sanitized suite
# passes its compiler and sanitizer flags, which the library's archives need
# at link time.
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
set(compiler "")
if(CONSUMER_CXX)
  set(compiler -DCMAKE_CXX_COMPILER=${CONSUMER_CXX})
endif()
set(scenario ${SOURCE_DIR}/configs/paper/fig2_homrcbf.yaml)
run_step("hocbf-sim run" ${prefix}/bin/hocbf-sim run ${scenario} --set simulation.duration=3
         -o ${WORK}/cli -q)
file(STRINGS ${WORK}/cli/summary.yaml min_distance REGEX "^min_distance: ")
string(REPLACE "min_distance: " "" min_distance "${min_distance}")
set(expected "steps 60 rows 60 min_distance ${min_distance} collided 0\n")

set(variant 0)
foreach(flags "" "-march=native -O2")
  math(EXPR variant "${variant} + 1")
  set(consumer_dir ${WORK}/consumer-${variant})
  string(STRIP "${CONSUMER_FLAGS} ${flags}" all_flags)
  run_step("configuring examples/cpp/consumer with '${all_flags}'" ${CMAKE_COMMAND}
           -S ${SOURCE_DIR}/examples/cpp/consumer -B ${consumer_dir} -DCMAKE_PREFIX_PATH=${prefix}
           -DCMAKE_BUILD_TYPE= "-DCMAKE_CXX_FLAGS=${all_flags}"
           "-DCMAKE_EXE_LINKER_FLAGS=${CONSUMER_FLAGS}" ${compiler} ${launcher})
  run_step("building examples/cpp/consumer with '${all_flags}'" ${CMAKE_COMMAND} --build
           ${consumer_dir})
  # The library's code does the arithmetic, so -march=native (and its FMA)
  # in the consumer's own file leaves the printed numbers alone.
  run_step("run_scenario built with '${all_flags}'" ${consumer_dir}/run_scenario ${scenario}
           simulation.duration=3)
  set(consumer "${step_output}")
  if(NOT consumer STREQUAL expected)
    message(FATAL_ERROR "run_scenario built with '${all_flags}' printed '${consumer}', "
                        "expected '${expected}'")
  endif()
  # A bad scenario: the library's one-line message, exit 2.
  execute_process(COMMAND ${consumer_dir}/run_scenario ${scenario} filter.epsilno=1
                  RESULT_VARIABLE status ERROR_VARIABLE err)
  if(NOT status EQUAL 2 OR NOT err MATCHES "^--set:1:16: filter.epsilno: unknown key")
    message(FATAL_ERROR "a bad override gave exit ${status} and '${err}' "
                        "(consumer built with '${all_flags}')")
  endif()
  message(STATUS "the consumer built with '${all_flags}' against ${prefix} printed: ${consumer}")
endforeach()
message(STATUS "installed ${count} headers")
file(REMOVE_RECURSE ${WORK})
