#--set
filter.epsilon=,
filter.epsilon=[1],
filter.type=!t ,
