# Environment I randomised (issue 17, docs/generalisation.md): the start anywhere
# in a box at the start altitude with any heading, the goal anywhere in
# [-2, 4]^2. The box keeps every query flyable in the 20 s of descent: the
# farthest pair is 31 m apart, against 40 m of flight.
name: env1-random
bounds: {x: [-5, 25], y: [-5, 25], z: [0, 10]}
start: {x: [12, 20], y: [12, 20], z: 10, psi: [0, 6.283185307179586], psi_dot: 0}
goal: {x: [-2, 4], y: [-2, 4]}
landing: {lx: 0.2, ly: 0.2}
kinematics: {v1: 2, v2: 0.5, dt: 0.1, tau: [-0.5, 0.5]}
reward: {k1: 0.001, k2: 0.0001, c1: 10, c2: 10, c3: 0.2}
obstacles: []
body_radius: 0.1
terminate_on_collision: false
