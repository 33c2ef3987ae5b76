# Environment II of the paper: nine cylinders of radius 1 on a grid.
name: env2
bounds: {x: [-5, 25], y: [-5, 25], z: [0, 10]}
start: {x: 20, y: 20, z: 10, psi: 3.9269908169872414, psi_dot: 0}  # psi = 5 pi / 4
goal: {x: 0, y: 0}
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
