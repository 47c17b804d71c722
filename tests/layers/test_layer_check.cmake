# cmake/check_layers.cmake on a copy of src/: the real tree passes, an
# include allowed by the layers passes, and every kind of offence, planted one
# at a time, fails with its FILE:LINE and the layers involved.
#   cmake -DHOCBF_SOURCE_DIR=<repo> -DWORK=<scratch folder> -P test_layer_check.cmake
cmake_minimum_required(VERSION 3.18)
include(${CMAKE_CURRENT_LIST_DIR}/plant.cmake)

set(copy "${WORK}/src")
set(failures 0)

function(fresh_copy)
  file(REMOVE_RECURSE "${WORK}")
  file(MAKE_DIRECTORY "${copy}")
  file(COPY "${HOCBF_SOURCE_DIR}/src/hocbf" "${HOCBF_SOURCE_DIR}/src/layers.cmake"
       DESTINATION "${copy}")
endfunction()

# Runs the check on the copy into RC and OUT (stdout and stderr).
function(run_check rc_var out_var)
  execute_process(
    COMMAND ${CMAKE_COMMAND} -DHOCBF_SRC=${copy}/hocbf -DHOCBF_LAYERS_FILE=${copy}/layers.cmake
            -P ${HOCBF_SOURCE_DIR}/cmake/check_layers.cmake
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  set(${rc_var} "${rc}" PARENT_SCOPE)
  set(${out_var} "${out}" PARENT_SCOPE)
endfunction()

function(fail what out)
  message(NOTICE "FAIL: ${what}\n--- check output:\n${out}---")
  math(EXPR n "${failures} + 1")
  set(failures ${n} PARENT_SCOPE)
endfunction()

# expect_pass(NAME): the check on the copy as it is now succeeds.
function(expect_pass name)
  run_check(rc out)
  if(NOT rc EQUAL 0)
    fail("${name}: expected the check to pass, it exited ${rc}" "${out}")
  else()
    message(STATUS "ok: ${name}")
  endif()
  set(failures ${failures} PARENT_SCOPE)
endfunction()

# expect_offence(NAME EXPECTED): the check fails and prints EXPECTED (a plain
# string) as one error; exactly one offence is reported.
function(expect_offence name expected)
  run_check(rc out)
  string(FIND "${out}" "${expected}" at)
  string(REGEX MATCHALL ": error: " errors "${out}")
  list(LENGTH errors n_errors)
  if(rc EQUAL 0)
    fail("${name}: expected the check to fail, it passed" "${out}")
  elseif(at EQUAL -1)
    fail("${name}: expected the message '${expected}'" "${out}")
  elseif(NOT n_errors EQUAL 1)
    fail("${name}: expected one offence, got ${n_errors}" "${out}")
  else()
    message(STATUS "ok: ${name}")
  endif()
  set(failures ${failures} PARENT_SCOPE)
endfunction()

set(h "${copy}/hocbf")

fresh_copy()
expect_pass("the tree as it is")

# Allowed: filter reaches model through robust and barrier; a file includes
# its own layer; an include inside a // comment is not an include.
plant_line("${h}/filter/filter_settings.hpp" 3 "#include \"hocbf/model/unicycle.hpp\"")
plant_line("${h}/filter/filter_settings.hpp" 3 "#include \"hocbf/filter/filter_outcome.hpp\"")
plant_line("${h}/filter/filter_settings.hpp" 3 "// #include \"hocbf/config/scenario.hpp\"")
expect_pass("includes down the layers, and a commented-out one")

# Domain code including config/ (what issue 10 forbids): the scenario ...
fresh_copy()
plant_line("${h}/filter/filter_settings.hpp" 3 "#include \"hocbf/config/scenario.hpp\"")
expect_offence("filter/ includes the scenario"
  "${h}/filter/filter_settings.hpp:4: error: #include \"hocbf/config/scenario.hpp\": layer 'filter' may not include layer 'scenario' (it may include: base, expression, model, barrier, robust, filter;")

# ... and the reader.
fresh_copy()
plant_line("${h}/barrier/class_k.hpp" 0 "#include \"hocbf/config/scenario_reader.hpp\"")
expect_offence("barrier/ includes the reader"
  "${h}/barrier/class_k.hpp:1: error: #include \"hocbf/config/scenario_reader.hpp\": layer 'barrier' may not include layer 'config'")

# A sibling layer is not below: control/ may not use barrier/ (angle brackets,
# spaces after the #).
fresh_copy()
plant_line("${h}/control/rk4.hpp" 5 "#  include <hocbf/barrier/class_k.hpp>")
expect_offence("control/ includes barrier/ (a sibling)"
  "${h}/control/rk4.hpp:6: error: #include <hocbf/barrier/class_k.hpp>: layer 'control' may not include layer 'barrier' (it may include: base, expression, model, control;")

# Within one folder: config/scenario.hpp (layer scenario) is below the reader.
fresh_copy()
plant_line("${h}/config/scenario.hpp" 10 "#include \"hocbf/config/scenario_reader.hpp\"")
expect_offence("the scenario includes the reader of its own folder"
  "${h}/config/scenario.hpp:11: error: #include \"hocbf/config/scenario_reader.hpp\": layer 'scenario' may not include layer 'config'")

# The lowest layer includes the highest.
fresh_copy()
plant_line("${h}/types.hpp" 2 "#include \"hocbf/sweep/sweep_plan.hpp\"")
expect_offence("base includes sweep/"
  "${h}/types.hpp:3: error: #include \"hocbf/sweep/sweep_plan.hpp\": layer 'base' may not include layer 'sweep' (it may include: base;")

# A relative include would get around the check: refused.
fresh_copy()
plant_line("${h}/sensing/random.hpp" 2 "#include \"../config/scenario.hpp\"")
expect_offence("a relative include"
  "${h}/sensing/random.hpp:3: error: #include \"../config/scenario.hpp\": the library's headers are included as \"hocbf/<path>\"")

# A file in a folder that no layer holds.
fresh_copy()
file(WRITE "${h}/plugins/extra.hpp" "#pragma once\n")
expect_offence("a folder of no layer"
  "${h}/plugins/extra.hpp:1: error: belongs to no layer")

if(failures GREATER 0)
  message(FATAL_ERROR "${failures} case(s) failed")
endif()
file(REMOVE_RECURSE "${WORK}")
