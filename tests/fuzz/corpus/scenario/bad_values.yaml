simulation: {duration: 10, control_period: 0}
#--set
obstacles.0.radius=0
=1
filter
controller.goal.5=1
