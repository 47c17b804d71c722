# The Python module `hocbf` (docs/python.md): build/python/hocbf.<abi>.so,
# importable with PYTHONPATH=build/python. On by default when pybind11 and a
# Python with numpy are found (-DHOCBF_BUILD_PYTHON=OFF turns it off);
# `pip install --no-build-isolation .` builds it through setup.py.
# One translation unit a concern, so that pybind11's templates do not all
# land in one file: the module and errors, scenario and run, the safety
# filter, sweep and bound map, the estimator and sensors.
if(HOCBF_SANITIZE OR HOCBF_BUILD_FUZZ)
  # An extension module under ASan would need libasan preloaded into Python.
  message(STATUS "Python module hocbf: not built (sanitizer or fuzz build)")
  return()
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
  estimator.cpp)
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
