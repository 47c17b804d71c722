# Tests of the sim concern.
hocbf_add_test(test_sim sim/test_cvode_integrator.cpp sim/test_cvode_roots.cpp)
