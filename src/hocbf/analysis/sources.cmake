# Sources of the analysis concern (explicit list).
