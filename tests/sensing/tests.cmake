# Tests of the sensing concern.
hocbf_add_test(test_sensing sensing/test_random.cpp sensing/test_sensing_model.cpp)
# The estimators: their pieces against references, and in the closed loop.
hocbf_add_test(test_estimation sensing/test_estimators.cpp sensing/test_estimation_loop.cpp)
# The estimators at the edges of double precision (issue 22: A9, A10, A11).
hocbf_add_test(test_estimator_numerics sensing/test_estimator_numerics.cpp)
