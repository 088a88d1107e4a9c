# peg_in_hole with 0.008 of play per side (1.6% of the width): under Box2D's skins at the parts' size
# (0.01 per shape), which would close the hole; cmdp runs Box2D at a length factor of 10 here
# (box2d_def_for), and it plans (tests/engines, tests/mdp/entry_states.cpp).
name: tight_hole
description: peg_in_hole with 0.008 of play per side
body:
  - [[-0.25, -1.0], [0.25, -1.0], [0.25, 0.0], [-0.25, 0.0]]
obstacles:
  - [[-2.6, -1.2], [-0.258, -1.2], [-0.258, 0.0], [-2.6, 0.0]]     # surface left of the hole
  - [[0.258, -1.2], [2.6, -1.2], [2.6, 0.0], [0.258, 0.0]]         # surface right of the hole
  - [[-0.258, -1.2], [0.258, -1.2], [0.258, -1.0], [-0.258, -1.0]]   # bottom of the hole
workspace:
  x: [-1.7, 1.7]
  y: [-0.1, 2.8]
  theta: [-0.5, 0.5]
  angular_weight: 1.0    # the peg's tip is 1.0 from the pivot: a tilt of t moves it by about t
goals:
  # The peg's tip at least 0.2 into the hole; with 0.025 of play that also fixes x and theta.
  inserted: {x: [-0.03, 0.03], y: [-0.1, 0.8], theta: [-0.2, 0.2]}
start: {name: above_surface, x: [-1.5, 1.5], y: [2.0, 2.6], theta: [-0.3, 0.3]}
physics: {friction: 0.5, dt: 0.1, substeps: 5}
noise: {model: gaussian, sigma: 0.167}
task: {gamma: 0.98, step_budget: 40}
