# Tests of the model concern.
hocbf_add_test(test_model model/test_unicycle.cpp)
