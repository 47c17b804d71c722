# Sources of the sweep concern (explicit list).
