# Sources of the sensing concern (explicit list).
