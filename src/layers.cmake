# The layers of the library, lowest first: which files of src/hocbf/ each
# layer holds and which layers it may include. src/CMakeLists.txt makes one
# target per layer from this table (hocbf_<layer>, linking only the layers
# named here), and cmake/check_layers.cmake fails the build on an #include
# that goes against it (docs/architecture.md, "Layers").
#
#   hocbf_layer(NAME [DIRS folder...] [FILES file...] [DEPS layer...])
#
# DIRS: folders under src/hocbf/ ("." is src/hocbf/ itself) whose files belong
# to the layer; FILES: single files (paths under src/hocbf/) that belong to it
# whatever their folder (a folder may hold a lower layer's files, e.g. the
# settings a lower layer gathers). DEPS: the layers it builds on, declared
# before it; a file may include its own layer's files and those of every layer
# reachable through DEPS, nothing else.

set(HOCBF_LAYERS "")

function(hocbf_layer name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "DIRS;FILES;DEPS")
  if(arg_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "src/layers.cmake: layer ${name}: unexpected '${arg_UNPARSED_ARGUMENTS}'")
  endif()
  set(reach ${name})
  foreach(dep IN LISTS arg_DEPS)
    if(NOT dep IN_LIST HOCBF_LAYERS)
      message(FATAL_ERROR "src/layers.cmake: layer ${name} builds on '${dep}', "
                          "which is not a layer declared before it")
    endif()
    list(APPEND reach ${HOCBF_LAYER_${dep}_REACH})
  endforeach()
  list(REMOVE_DUPLICATES reach)
  foreach(file IN LISTS arg_FILES)
    if(DEFINED HOCBF_LAYER_OF_FILE_${file})
      message(FATAL_ERROR "src/layers.cmake: ${file} is in two layers "
                          "(${HOCBF_LAYER_OF_FILE_${file}} and ${name})")
    endif()
    set(HOCBF_LAYER_OF_FILE_${file} ${name} PARENT_SCOPE)
  endforeach()
  foreach(dir IN LISTS arg_DIRS)
    if(DEFINED HOCBF_LAYER_OF_DIR_${dir})
      message(FATAL_ERROR "src/layers.cmake: folder ${dir} is in two layers "
                          "(${HOCBF_LAYER_OF_DIR_${dir}} and ${name})")
    endif()
    set(HOCBF_LAYER_OF_DIR_${dir} ${name} PARENT_SCOPE)
  endforeach()
  set(HOCBF_LAYER_${name}_DEPS "${arg_DEPS}" PARENT_SCOPE)
  # REACH: the layer itself and every layer below it through DEPS.
  set(HOCBF_LAYER_${name}_REACH "${reach}" PARENT_SCOPE)
  set(HOCBF_LAYERS ${HOCBF_LAYERS} ${name} PARENT_SCOPE)
endfunction()

# The layer of FILE (a path under src/hocbf/) into OUT; empty when none.
function(hocbf_layer_of file out)
  get_filename_component(dir "${file}" DIRECTORY)
  if(dir STREQUAL "")
    set(dir ".")
  endif()
  if(DEFINED HOCBF_LAYER_OF_FILE_${file})
    set(${out} ${HOCBF_LAYER_OF_FILE_${file}} PARENT_SCOPE)
  elseif(DEFINED HOCBF_LAYER_OF_DIR_${dir})
    set(${out} ${HOCBF_LAYER_OF_DIR_${dir}} PARENT_SCOPE)
  else()
    set(${out} "" PARENT_SCOPE)
  endif()
endfunction()

# Types, errors, diagnostics, value rules, version, the stop request, the
# NLopt handle; dual and uncertain numbers.
hocbf_layer(base DIRS . math)
# The expression engine: text -> a compiled program, evaluated for every
# scalar (double, Dual, MultiDual).
hocbf_layer(expression DIRS expression DEPS base)
# The systems: f and g templated on the scalar, names, units, input bounds.
hocbf_layer(model DIRS model DEPS base expression)
# Barrier kinds, class-K functions, the derivative chain (the expression
# barrier compiles its h with the expression engine).
hocbf_layer(barrier DIRS barrier DEPS model expression)
# Lipschitz constants.
hocbf_layer(robust DIRS robust DEPS barrier)
# The safety filters and their solver layer.
hocbf_layer(filter DIRS filter DEPS robust)
# Performance controllers: they know nothing of barriers.
hocbf_layer(control DIRS control DEPS model)
# Sensing error models and the estimator interface.
hocbf_layer(sensing DIRS sensing DEPS barrier)
# CVODE with root finding on the barriers, and the run's time settings.
hocbf_layer(integrator
  FILES sim/cvode_integrator.hpp sim/cvode_integrator.cpp sim/simulation_settings.hpp
  DEPS barrier)
# The scenario: the aggregate of every component's settings (with config's
# historical names of the diagnostics), and the one settings struct that lives
# in a folder above it (the bound map's).
hocbf_layer(scenario
  FILES config/scenario.hpp config/scenario.cpp config/diagnostics.hpp
        analysis/bound_map_settings.hpp
  DEPS filter control sensing integrator)
# The system registry: every component instantiated for every system.
hocbf_layer(systems DIRS systems DEPS scenario)
# Output folders and files, CSV reading, hashes, the number format of files.
hocbf_layer(io DIRS io DEPS base)
# The YAML document and the strict scenario reader.
hocbf_layer(config DIRS config DEPS systems io)
# The closed loop and scenario loading.
hocbf_layer(sim DIRS sim DEPS config)
# A run's trajectory.csv and summary.yaml.
hocbf_layer(output FILES io/run_output.hpp io/run_output.cpp io/yaml_format.hpp DEPS sim io)
# Error bounds and the bound map.
hocbf_layer(analysis DIRS analysis DEPS output)
# Sweeps: plan, runner, journal, table.
hocbf_layer(sweep DIRS sweep DEPS sim io)
