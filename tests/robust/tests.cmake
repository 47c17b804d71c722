# Tests of the robust concern.
hocbf_add_test(test_robust robust/test_lipschitz.cpp)
