# Tests of the io concern.
