# A 0.5 x 1.6 peg that must go at least 0.7 into a 1.5-deep hole with 0.025 of play per side (SE2).
# With few contact samples (30) and no entry states the hole has no states of its own and every
# trial fails; the plan grown where the goal is entered succeeds (tests/mdp/entry_states.cpp).
# Its scale is 1 (not the body's largest side, 1.6), so that its play per side, 0.0275, leaves Box2D at
# its length factor 1 (at scale 1.6 the play is 0.017 scales, and Box2D runs 4.7 times finer).
name: deep_hole
scale: 1.0
description: a 0.5 x 1.6 peg at least 0.7 into a 0.555 wide, 1.5 deep hole
body:
  - [[-0.25, -1.6], [0.25, -1.6], [0.25, 0.0], [-0.25, 0.0]]
obstacles:
  - [[-2.6, -1.7], [-0.2775, -1.7], [-0.2775, 0.0], [-2.6, 0.0]]
  - [[0.2775, -1.7], [2.6, -1.7], [2.6, 0.0], [0.2775, 0.0]]
  - [[-0.2775, -1.7], [0.2775, -1.7], [0.2775, -1.5], [-0.2775, -1.5]]
workspace:
  x: [-1.7, 1.7]
  y: [-0.1, 3.4]
  theta: [-0.5, 0.5]
  angular_weight: 1.6
goals:
  inserted: {x: [-0.1, 0.1], y: [-0.1, 0.9], theta: [-0.2, 0.2]}
start: {name: above_surface, x: [-1.5, 1.5], y: [2.6, 3.2], theta: [-0.3, 0.3]}
physics: {friction: 0.5, dt: 0.1, substeps: 5}
noise: {model: gaussian, sigma: 0.167}
task: {gamma: 0.98, step_budget: 60}
