# Tests of the control concern.
