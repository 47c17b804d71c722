# The Python module `hocbf` (docs/python.md): build/python/hocbf.<abi>.so,
# importable with PYTHONPATH=build/python. On by default when pybind11 and a
# Python with numpy are found (-DHOCBF_BUILD_PYTHON=OFF turns it off);
# `pip install --no-build-isolation .` builds it through setup.py.
# One translation unit a concern, so that pybind11's templates do not all
# land in one file: the module and errors, scenario and run, the safety
# filter, sweep and bound map, the estimator and sensors.
if(HOCBF_BUILD_FUZZ)
  message(STATUS "Python module hocbf: not built (fuzz build)")
  return()
endif()
# The sanitized build (HOCBF_SANITIZE) builds the module too, instrumented as
# the library. A shared module gets no sanitizer runtime of its own (the
# compiler links it into executables only), so the interpreter that imports it
# must have the runtime loaded first: the python.* tests run it with
# HOCBF_PYTHON_PRELOAD as LD_PRELOAD (tests/python/tests.cmake). clang's
# shared ASan runtime carries UBSan's handlers too; GCC has two libraries.
set(HOCBF_PYTHON_PRELOAD "")
if(HOCBF_SANITIZE)
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    set(hocbf_sanitizer_runtimes libclang_rt.asan-${CMAKE_SYSTEM_PROCESSOR}.so)
  else()
    set(hocbf_sanitizer_runtimes libasan.so libubsan.so)
  endif()
  foreach(runtime IN LISTS hocbf_sanitizer_runtimes)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=${runtime}
                    OUTPUT_VARIABLE runtime_path OUTPUT_STRIP_TRAILING_WHITESPACE)
    # -print-file-name prints the name alone when it finds no such file.
    if(NOT IS_ABSOLUTE "${runtime_path}" OR NOT EXISTS "${runtime_path}")
      message(STATUS "Python module hocbf: not built: no ${runtime} for the sanitized "
                     "interpreter (${CMAKE_CXX_COMPILER} -print-file-name=${runtime})")
      return()
    endif()
    list(APPEND HOCBF_PYTHON_PRELOAD ${runtime_path})
  endforeach()
  # LD_PRELOAD separates its libraries with spaces or colons.
  string(REPLACE ";" ":" HOCBF_PYTHON_PRELOAD "${HOCBF_PYTHON_PRELOAD}")
endif()
include(${PROJECT_SOURCE_DIR}/cmake/find_python_with_numpy.cmake)
hocbf_find_python_with_numpy()
if(HOCBF_PYTHON_WHY)
  message(STATUS "Python module hocbf: not built: ${HOCBF_PYTHON_WHY}")
  return()
endif()
find_package(Python 3 COMPONENTS Interpreter Development.Module)
if(NOT Python_Development.Module_FOUND)
  message(STATUS "Python module hocbf: not built: no Python headers for ${Python_EXECUTABLE} "
                 "(Debian: python3-dev)")
  return()
endif()
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "Python module hocbf: not built: pybind11 not found (Debian: pybind11-dev)")
  return()
endif()
message(STATUS "Python module hocbf: for ${Python_EXECUTABLE} (Python ${Python_VERSION}), "
               "pybind11 ${pybind11_VERSION}")

# NO_EXTRAS: no link-time optimisation or stripping (they cost link time
# and buy nothing for glue code); symbols hidden as pybind11 wants.
pybind11_add_module(hocbf_python MODULE NO_EXTRAS
  hocbf_module.cpp
  scenario_run.cpp
  safety_filter.cpp
  sweep_bound_map.cpp
  estimator.cpp
  expression_objects.cpp)
set_target_properties(hocbf_python PROPERTIES
  OUTPUT_NAME hocbf
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
target_link_libraries(hocbf_python PRIVATE hocbf::core)
# Glue code at -O1, as the test programs: it only converts arguments and
# calls the library (built with the build type's flags), and pybind11's
# templates compile in 60 % of the CPU time of -O3.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(hocbf_python PRIVATE -O1)
endif()

# A shared module can only take position-independent code: the library's
# layer archives are compiled with -fPIC when the module is built (no change
# to the numbers; on x86-64 the cost is nil).
get_target_property(hocbf_python_layers hocbf_core INTERFACE_LINK_LIBRARIES)
foreach(layer IN LISTS hocbf_python_layers)
  set_property(TARGET ${layer} PROPERTY POSITION_INDEPENDENT_CODE ON)
endforeach()

set(HOCBF_PYTHON_MODULE_DIR ${CMAKE_BINARY_DIR}/python PARENT_SCOPE)
set(HOCBF_PYTHON_FOUND ON PARENT_SCOPE)
set(HOCBF_PYTHON_PRELOAD "${HOCBF_PYTHON_PRELOAD}" PARENT_SCOPE)
