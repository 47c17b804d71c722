# Tests of the robust concern.
