obstacles: []
filter: {type: none}
sensing: {error: {type: random_bias, magnitude: 1}}
simulation: {duration: 1, control_period: 0.5, rel_tol: 1e-6, abs_tol: 1e-8}
#--set
controller.weights.goal=0.5
controller.max_time=0.5
