# env2's start and goal, but the landing square is walled in by a ring of
# 16 overlapping cylinders (radius 0.35, centres 1.2 m from the goal):
# no path can land. Planners must report no solution and stop at their
# time limit.
name: walled_goal
bounds: {x: [-5, 25], y: [-5, 25], z: [0, 10]}
start: {x: 20, y: 20, z: 10, psi: 3.9269908169872414, psi_dot: 0}
goal: {x: 0, y: 0}
landing: {lx: 0.2, ly: 0.2}
kinematics: {v1: 2, v2: 0.5, dt: 0.1, tau: [-0.5, 0.5]}
reward: {k1: 0.001, k2: 0.0001, c1: 10, c2: 10, c3: 0.2}
obstacles:
  - {x: 1.200000, y: 0.000000, radius: 0.35}
  - {x: 1.108655, y: 0.459220, radius: 0.35}
  - {x: 0.848528, y: 0.848528, radius: 0.35}
  - {x: 0.459220, y: 1.108655, radius: 0.35}
  - {x: 0.000000, y: 1.200000, radius: 0.35}
  - {x: -0.459220, y: 1.108655, radius: 0.35}
  - {x: -0.848528, y: 0.848528, radius: 0.35}
  - {x: -1.108655, y: 0.459220, radius: 0.35}
  - {x: -1.200000, y: 0.000000, radius: 0.35}
  - {x: -1.108655, y: -0.459220, radius: 0.35}
  - {x: -0.848528, y: -0.848528, radius: 0.35}
  - {x: -0.459220, y: -1.108655, radius: 0.35}
  - {x: -0.000000, y: -1.200000, radius: 0.35}
  - {x: 0.459220, y: -1.108655, radius: 0.35}
  - {x: 0.848528, y: -0.848528, radius: 0.35}
  - {x: 1.108655, y: -0.459220, radius: 0.35}
body_radius: 0.1
terminate_on_collision: false
