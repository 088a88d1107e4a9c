# SE2 peg-in-hole with Coulomb friction and no gravity (paper, Section V-A).
# The body frame's origin is the grasp pivot at the top of the peg, 0.5 above its centroid.
# The hole is 0.055 wider than the peg: 0.025 of play once Box2D's skins touch (they rest 0.015
# apart). Calibrated so that contact matters (docs/reproducing-the-paper.md): with the paper's noise
# (sigma = 0.167) and a 40-step budget the tuned waypoint controller succeeds in about half the trials.
name: peg_in_hole
description: a 0.5 x 1.0 peg grasped at its top end into a 0.555 wide, 1.0 deep hole
body:
  - [[-0.25, -1.0], [0.25, -1.0], [0.25, 0.0], [-0.25, 0.0]]
obstacles:
  - [[-2.6, -1.2], [-0.2775, -1.2], [-0.2775, 0.0], [-2.6, 0.0]]     # surface left of the hole
  - [[0.2775, -1.2], [2.6, -1.2], [2.6, 0.0], [0.2775, 0.0]]         # surface right of the hole
  - [[-0.2775, -1.2], [0.2775, -1.2], [0.2775, -1.0], [-0.2775, -1.0]]   # bottom of the hole
workspace:
  x: [-1.7, 1.7]
  y: [-0.1, 2.8]
  theta: [-0.5, 0.5]
  angular_weight: 1.0    # the peg's tip is 1.0 from the pivot: a tilt of t moves it by about t
goals:
  # The peg's tip at least 0.2 into the hole; with 0.025 of play that also fixes x and theta.
  inserted: {x: [-0.1, 0.1], y: [-0.1, 0.8], theta: [-0.2, 0.2]}
start: {name: above_surface, x: [-1.5, 1.5], y: [2.0, 2.6], theta: [-0.3, 0.3]}
physics: {friction: 0.5, dt: 0.1, substeps: 5}
noise: {model: gaussian, sigma: 0.167}
task: {gamma: 0.98, step_budget: 40}
localize: {shift_x: [-0.05, 0.05], step: 0.005}
