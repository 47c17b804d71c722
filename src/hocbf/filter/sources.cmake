# Sources of the filter concern (explicit list).
