add_executable(hocbf-sim
  main.cpp
  common.cpp
  cmd_run.cpp
  cmd_validate.cpp
  cmd_filter.cpp
  cmd_bound_map.cpp
  cmd_sweep.cpp
  progress.cpp
  stop_on_signals.cpp)
target_link_libraries(hocbf-sim PRIVATE hocbf::core CLI11::CLI11)
