# Sources of the robust concern (explicit list).
