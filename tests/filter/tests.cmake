# Tests of the filter concern.
