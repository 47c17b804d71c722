# The library, one target per layer (src/layers.cmake: the layers, their files
# and what each builds on; docs/architecture.md, "Layers"), and hocbf::core,
# which links them all. Each concern keeps its explicit source list in its own
# folder's sources.cmake, which appends to HOCBF_CORE_SOURCES; every source
# goes to the target of its layer.
set(HOCBF_CORE_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/hocbf/version.cpp
                       ${CMAKE_CURRENT_SOURCE_DIR}/hocbf/interrupt.cpp
                       ${CMAKE_CURRENT_SOURCE_DIR}/hocbf/worker_threads.cpp)
set(HOCBF_SRC ${CMAKE_CURRENT_SOURCE_DIR}/hocbf)
foreach(concern expression model barrier robust sensing control filter systems sim config io analysis sweep)
  include(${HOCBF_SRC}/${concern}/sources.cmake)
endforeach()
include(${CMAKE_CURRENT_SOURCE_DIR}/layers.cmake)

# The layer check: every #include of a library file goes down the layers
# (cmake/check_layers.cmake). It runs before any layer compiles and again
# whenever a file under src/hocbf/ changes; an offence fails the build.
file(GLOB_RECURSE HOCBF_LAYERED_FILES CONFIGURE_DEPENDS
  ${HOCBF_SRC}/*.h ${HOCBF_SRC}/*.hpp ${HOCBF_SRC}/*.cpp)
set(HOCBF_LAYER_CHECK_STAMP ${CMAKE_CURRENT_BINARY_DIR}/layer_check.stamp)
add_custom_command(
  OUTPUT ${HOCBF_LAYER_CHECK_STAMP}
  COMMAND ${CMAKE_COMMAND} -DHOCBF_SRC=${HOCBF_SRC}
          -DHOCBF_LAYERS_FILE=${CMAKE_CURRENT_SOURCE_DIR}/layers.cmake
          -P ${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake
  COMMAND ${CMAKE_COMMAND} -E touch ${HOCBF_LAYER_CHECK_STAMP}
  DEPENDS ${HOCBF_LAYERED_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/layers.cmake
          ${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake
  COMMENT "Checking that every #include in src/hocbf goes down the layers"
  VERBATIM)
add_custom_target(hocbf_layer_check DEPENDS ${HOCBF_LAYER_CHECK_STAMP})

foreach(source IN LISTS HOCBF_CORE_SOURCES)
  file(RELATIVE_PATH file ${HOCBF_SRC} ${source})
  hocbf_layer_of(${file} layer)
  if(NOT layer)
    message(FATAL_ERROR "${source} belongs to no layer of src/layers.cmake")
  endif()
  list(APPEND HOCBF_LAYER_${layer}_SOURCES ${source})
endforeach()

include(GNUInstallDirs)
# hocbf_<layer> (alias hocbf::<layer>): a static library when the layer has
# sources, an INTERFACE library when it is headers only. It links only the
# layers it builds on; the include root is src/ for all, so the include check
# above is what keeps each layer to the layers below it.
foreach(layer IN LISTS HOCBF_LAYERS)
  set(target hocbf_${layer})
  if(HOCBF_LAYER_${layer}_SOURCES)
    add_library(${target} STATIC ${HOCBF_LAYER_${layer}_SOURCES})
    set(scope PUBLIC)
    add_dependencies(${target} hocbf_layer_check)
  else()
    add_library(${target} INTERFACE)
    set(scope INTERFACE)
  endif()
  add_library(hocbf::${layer} ALIAS ${target})
  target_include_directories(${target} ${scope} $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                                                $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  foreach(dep IN LISTS HOCBF_LAYER_${layer}_DEPS)
    target_link_libraries(${target} ${scope} hocbf_${dep})
  endforeach()
endforeach()
if(NOT TARGET hocbf_base OR NOT HOCBF_LAYER_base_SOURCES)
  message(FATAL_ERROR "src/layers.cmake: the base layer must have sources (it carries the layer check)")
endif()

# What each layer needs from outside (headers that include a package's are PUBLIC).
target_compile_definitions(hocbf_base PUBLIC HOCBF_VERSION="${PROJECT_VERSION}")
# The layout of a fixed-size Eigen member (its alignment, and so the offsets
# and size of every struct that holds one) and Eigen's heap alignment depend
# on the instruction set a file is compiled for: 16 bytes for SSE2, 32 with
# AVX, 64 with AVX-512. Every file of the library and of a program built
# against it must agree, or a struct made on one side is freed or read on the
# other with the wrong layout (a consumer built with -march=native crashed).
# These definitions fix both at 16 here and, through the installed targets,
# in every consumer (docs/cpp-api.md, "Compiler flags"); they are Eigen's
# SSE2 defaults, so the library's own code is the same as without them.
target_compile_definitions(hocbf_base PUBLIC EIGEN_MAX_ALIGN_BYTES=16 EIGEN_MAX_STATIC_ALIGN_BYTES=16)
target_link_libraries(hocbf_base PUBLIC Eigen3::Eigen NLopt::nlopt)  # types.hpp, nlopt_handle.hpp
target_link_libraries(hocbf_integrator
  PRIVATE SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared SUNDIALS::sunlinsoldense_shared
          SUNDIALS::sunmatrixdense_shared)
target_link_libraries(hocbf_config PUBLIC yaml-cpp)  # yaml_document.hpp
target_link_libraries(hocbf_sweep PUBLIC Threads::Threads)
target_link_libraries(hocbf_analysis PUBLIC Threads::Threads)

# hocbf::core: the whole library, for the apps, tests and benchmarks.
add_library(hocbf_core INTERFACE)
add_library(hocbf::core ALIAS hocbf_core)
foreach(layer IN LISTS HOCBF_LAYERS)
  target_link_libraries(hocbf_core INTERFACE hocbf_${layer})
endforeach()
