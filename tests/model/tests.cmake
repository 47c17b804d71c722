# Tests of the model concern.
