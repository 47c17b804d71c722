# Tests of the io concern.
hocbf_add_test(test_io_files io/test_input_files.cpp io/test_output_errors.cpp)
