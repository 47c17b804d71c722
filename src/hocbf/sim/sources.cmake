# Sources of the sim concern (explicit list).
