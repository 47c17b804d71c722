# Sources of the barrier concern (explicit list).
