# Sources of the model concern (explicit list).
