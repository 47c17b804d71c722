# Tests of the robust concern.
hocbf_add_test(test_robust robust/test_lipschitz.cpp)
# Its own program: analytic constants of a moving circle (issue 23).
hocbf_add_test(test_moving_lipschitz robust/test_moving_lipschitz.cpp)
