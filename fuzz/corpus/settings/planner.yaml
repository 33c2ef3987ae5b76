goal_bias: 0.1
