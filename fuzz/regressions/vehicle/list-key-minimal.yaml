hexarotor: {[1, 2]: 3}
