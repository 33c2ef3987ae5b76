# Environment II randomised (issue 17, docs/generalisation.md): the paper's
# nine cylinders; the start anywhere in the open corner beyond them
# (x, y in [16.5, 20]: the nearest margin ends at 16.2) with any heading,
# the goal anywhere in [-2, 4]^2, every landing square clear of the margins.
name: env2-random
bounds: {x: [-5, 25], y: [-5, 25], z: [0, 10]}
start: {x: [16.5, 20], y: [16.5, 20], z: 10, psi: [0, 6.283185307179586], psi_dot: 0}
goal: {x: [-2, 4], y: [-2, 4]}
landing: {lx: 0.2, ly: 0.2}
kinematics: {v1: 2, v2: 0.5, dt: 0.1, tau: [-0.5, 0.5]}
reward: {k1: 0.001, k2: 0.0001, c1: 10, c2: 10, c3: 0.2}
obstacles:
  - {x: 5, y: 5, radius: 1}
  - {x: 5, y: 10, radius: 1}
  - {x: 5, y: 15, radius: 1}
  - {x: 10, y: 5, radius: 1}
  - {x: 10, y: 10, radius: 1}
  - {x: 10, y: 15, radius: 1}
  - {x: 15, y: 5, radius: 1}
  - {x: 15, y: 10, radius: 1}
  - {x: 15, y: 15, radius: 1}
body_radius: 0.1
terminate_on_collision: false
