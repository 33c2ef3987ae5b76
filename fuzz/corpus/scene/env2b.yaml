# Environment II-B of the paper: sixteen cylinders of radius 1. The paper gives
# no positions; this 4 x 4 grid is uavbench's choice.
name: env2b
bounds: {x: [-5, 25], y: [-5, 25], z: [0, 10]}
start: {x: 20, y: 20, z: 10, psi: 3.9269908169872414, psi_dot: 0}  # psi = 5 pi / 4
goal: {x: 0, y: 0}
landing: {lx: 0.2, ly: 0.2}
kinematics: {v1: 2, v2: 0.5, dt: 0.1, tau: [-0.5, 0.5]}
reward: {k1: 0.001, k2: 0.0001, c1: 10, c2: 10, c3: 0.2}
obstacles:
  - {x: 4, y: 4, radius: 1}
  - {x: 4, y: 8, radius: 1}
  - {x: 4, y: 12, radius: 1}
  - {x: 4, y: 16, radius: 1}
  - {x: 8, y: 4, radius: 1}
  - {x: 8, y: 8, radius: 1}
  - {x: 8, y: 12, radius: 1}
  - {x: 8, y: 16, radius: 1}
  - {x: 12, y: 4, radius: 1}
  - {x: 12, y: 8, radius: 1}
  - {x: 12, y: 12, radius: 1}
  - {x: 12, y: 16, radius: 1}
  - {x: 16, y: 4, radius: 1}
  - {x: 16, y: 8, radius: 1}
  - {x: 16, y: 12, radius: 1}
  - {x: 16, y: 16, radius: 1}
body_radius: 0.1
terminate_on_collision: false
