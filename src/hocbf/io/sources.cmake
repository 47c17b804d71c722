# Sources of the io concern (explicit list).
list(APPEND HOCBF_CORE_SOURCES
  ${HOCBF_SRC}/io/atomic_output.cpp
  ${HOCBF_SRC}/io/hidden_entries.cpp
  ${HOCBF_SRC}/io/output_file.cpp
  ${HOCBF_SRC}/io/output_folder.cpp
  ${HOCBF_SRC}/io/writer_lock.cpp
  ${HOCBF_SRC}/io/run_output.cpp
  ${HOCBF_SRC}/io/csv_table.cpp
  ${HOCBF_SRC}/io/input_file.cpp
  ${HOCBF_SRC}/io/filter_states.cpp)
