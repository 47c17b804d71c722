# Sources of the sweep concern (explicit list).
list(APPEND HOCBF_CORE_SOURCES
  ${HOCBF_SRC}/sweep/sweep_plan.cpp
  ${HOCBF_SRC}/sweep/sweep_journal.cpp
  ${HOCBF_SRC}/sweep/sweep_runner.cpp
  ${HOCBF_SRC}/sweep/sweep_table.cpp)
