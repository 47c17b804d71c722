# Google Benchmark programs (scripts/bench.sh runs them). Each concern's
# fragment adds its program with hocbf_add_bench.
function(hocbf_add_bench name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE hocbf::core benchmark::benchmark benchmark::benchmark_main)
  target_compile_definitions(${name} PRIVATE HOCBF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

foreach(part filter mpc loop bound_map estimation expression)
  include(${CMAKE_CURRENT_SOURCE_DIR}/${part}.cmake)
endforeach()
