filter: {epsilon: 1}
&a ,
