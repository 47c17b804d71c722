# Tests of the barrier concern.
