# hocbf::core, the library. Each concern keeps its explicit source list in its
# own folder's sources.cmake, which appends to HOCBF_CORE_SOURCES.
set(HOCBF_CORE_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/hocbf/version.cpp
                       ${CMAKE_CURRENT_SOURCE_DIR}/hocbf/interrupt.cpp)
set(HOCBF_SRC ${CMAKE_CURRENT_SOURCE_DIR}/hocbf)
foreach(concern model barrier robust sensing control filter systems sim config io analysis sweep)
  include(${HOCBF_SRC}/${concern}/sources.cmake)
endforeach()

add_library(hocbf_core ${HOCBF_CORE_SOURCES})
add_library(hocbf::core ALIAS hocbf_core)
target_include_directories(hocbf_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(hocbf_core PRIVATE -Wall -Wextra -Wpedantic)
target_compile_definitions(hocbf_core PUBLIC HOCBF_VERSION="${PROJECT_VERSION}")
target_link_libraries(hocbf_core
  PUBLIC Eigen3::Eigen
  PRIVATE SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared SUNDIALS::sunlinsoldense_shared
          SUNDIALS::sunmatrixdense_shared NLopt::nlopt yaml-cpp Threads::Threads)
