# The conformance suite over every registered system, barrier kind, sensing
# model, controller and filter.
hocbf_add_test(test_systems systems/test_conformance.cpp)
