# `cmake --install build --prefix DIR` (docs/cpp-api.md): the library's
# layer archives with hocbf::core, the public headers, the hocbf-sim binary,
# and hocbfConfig.cmake / hocbfConfigVersion.cmake for find_package(hocbf).
#
# The public headers are the entry points below (scenario loading, the
# runner and its rows and outputs, the safety filter, the systems, errors,
# the stop request, the version) and every library header they include,
# found here by following their #include "hocbf/..." lines: those are
# installed because a public header needs them, not as an interface of
# their own (docs/cpp-api.md lists both). Every other header (the solvers,
# the reader, sweeps, I/O internals) stays in the source tree.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(HOCBF_PUBLIC_HEADERS
  hocbf/sim/scenario_loading.hpp
  hocbf/sim/closed_loop.hpp
  hocbf/sim/step_sink.hpp
  hocbf/io/run_output.hpp
  hocbf/filter/safety_filter.hpp
  hocbf/systems/system_registry.hpp
  hocbf/model/system.hpp
  hocbf/errors.hpp
  hocbf/interrupt.hpp
  hocbf/version.hpp)

# The closure of HOCBF_PUBLIC_HEADERS under #include "hocbf/...".
set(hocbf_headers "")
set(hocbf_pending ${HOCBF_PUBLIC_HEADERS})
while(hocbf_pending)
  list(POP_FRONT hocbf_pending header)
  if(header IN_LIST hocbf_headers)
    continue()
  endif()
  if(NOT EXISTS ${PROJECT_SOURCE_DIR}/src/${header})
    message(FATAL_ERROR "cmake/install.cmake: ${header} is included but not in src/")
  endif()
  list(APPEND hocbf_headers ${header})
  file(STRINGS ${PROJECT_SOURCE_DIR}/src/${header} includes REGEX "^[ \t]*#[ \t]*include[ \t]+\"hocbf/")
  foreach(line IN LISTS includes)
    string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]+\"([^\"]+)\".*$" "\\1" included "${line}")
    list(APPEND hocbf_pending ${included})
  endforeach()
endwhile()
list(SORT hocbf_headers)
set(HOCBF_INSTALLED_HEADERS ${hocbf_headers})
foreach(header IN LISTS hocbf_headers)
  get_filename_component(folder ${header} DIRECTORY)
  install(FILES ${PROJECT_SOURCE_DIR}/src/${header}
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/${folder})
endforeach()

# The layers (hocbf::base ... hocbf::sweep) and hocbf::core, which links them all.
get_target_property(hocbf_layer_targets hocbf_core INTERFACE_LINK_LIBRARIES)
foreach(target IN LISTS hocbf_layer_targets)
  string(REGEX REPLACE "^hocbf_" "" layer ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${layer})
endforeach()
set_target_properties(hocbf_core PROPERTIES EXPORT_NAME core)
install(TARGETS ${hocbf_layer_targets} hocbf_core
        EXPORT hocbfTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS hocbf-sim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

set(hocbf_config_dir ${CMAKE_INSTALL_LIBDIR}/cmake/hocbf)
install(EXPORT hocbfTargets NAMESPACE hocbf:: DESTINATION ${hocbf_config_dir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/hocbfConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/hocbfConfig.cmake
                              INSTALL_DESTINATION ${hocbf_config_dir})
# 0.x: a minor version may change the interface.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/hocbfConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/hocbfConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/hocbfConfigVersion.cmake
        DESTINATION ${hocbf_config_dir})
