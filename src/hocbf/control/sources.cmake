# Sources of the control concern (explicit list).
