# Sources of the config concern (explicit list).
