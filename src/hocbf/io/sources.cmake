# Sources of the io concern (explicit list).
