simulation: {physics_rate: 500}
controller: {mode: fully_actuated}
