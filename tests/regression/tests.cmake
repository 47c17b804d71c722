# Tests of the regression concern.
