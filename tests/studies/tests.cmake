# A small version of the random_bias study (configs/studies/), run through the CLI.
hocbf_add_test(test_studies studies/test_study_random_bias.cpp)
add_dependencies(test_studies hocbf-sim)
