# Tests of the sensing concern.
hocbf_add_test(test_sensing sensing/test_random.cpp sensing/test_sensing_model.cpp)
