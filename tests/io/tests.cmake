# Tests of the io concern.
hocbf_add_test(test_io io/test_output_folder.cpp io/test_input_files.cpp io/test_output_errors.cpp)
