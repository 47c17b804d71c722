# Tests of the sim concern.
