# Tests of the io concern.
hocbf_add_test(test_io io/test_output_folder.cpp)
