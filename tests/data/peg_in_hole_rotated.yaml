# peg_in_hole turned by 90 degrees counter-clockwise (x, y, theta) -> (-y, x, theta + pi/2): the hole
# opens towards -x, the peg approaches lying down. The same task in every other respect (isotropic
# noise, the same action lattice): a controller that finds its approach direction from the scene
# does as well here as upright (tests/baselines/waypoint.cpp).
name: peg_in_hole_rotated
description: peg_in_hole turned by 90 degrees, the hole opening towards -x
body:
  - [[-0.25, -1.0], [0.25, -1.0], [0.25, 0.0], [-0.25, 0.0]]
obstacles:
  - [[1.2, -2.6], [1.2, -0.2775], [0, -0.2775], [0, -2.6]]
  - [[1.2, 0.2775], [1.2, 2.6], [0, 2.6], [0, 0.2775]]
  - [[1.2, -0.2775], [1.2, 0.2775], [1, 0.2775], [1, -0.2775]]
workspace:
  x: [-2.8, 0.1]
  y: [-1.7, 1.7]
  theta: [1.070796, 2.070796]
  angular_weight: 1.0
goals:
  inserted: {x: [-0.8, 0.1], y: [-0.1, 0.1], theta: [1.370796, 1.770796]}
start: {name: beside_surface, x: [-2.6, -2.0], y: [-1.5, 1.5], theta: [1.270796, 1.870796]}
physics: {friction: 0.5, dt: 0.1, substeps: 5}
noise: {model: gaussian, sigma: 0.167}
task: {gamma: 0.98, step_budget: 40}
