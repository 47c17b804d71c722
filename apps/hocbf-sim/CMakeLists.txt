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
# One translation unit for the whole program: every file includes CLI11 (a
# header-only library of about 100 000 preprocessed lines whose inline code
# each file compiled again). Compiled apart, the nine files cost about three
# times the CPU of this single one (docs/testing.md, "The build's time").
set_target_properties(hocbf-sim PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
