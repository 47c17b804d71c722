# Tests of the sensing concern.
