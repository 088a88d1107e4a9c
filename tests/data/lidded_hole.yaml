# peg_in_hole with a lid over the hole's mouth, 0.3 above the surface: the goal's states exist
# (the peg pushed in under the lid) but no way leads into them from above. cmdp plan must warn.
name: lidded_hole
body:
  - [[-0.25, -1.0], [0.25, -1.0], [0.25, 0.0], [-0.25, 0.0]]
obstacles:
  - [[-2.6, -1.2], [-0.2775, -1.2], [-0.2775, 0.0], [-2.6, 0.0]]
  - [[0.2775, -1.2], [2.6, -1.2], [2.6, 0.0], [0.2775, 0.0]]
  - [[-0.2775, -1.2], [0.2775, -1.2], [0.2775, -1.0], [-0.2775, -1.0]]
  - [[-0.6, 0.3], [0.6, 0.3], [0.6, 0.4], [-0.6, 0.4]]       # the lid
workspace: {x: [-1.7, 1.7], y: [-0.1, 2.8], theta: [-0.5, 0.5], angular_weight: 1.0}
goals:
  inserted: {x: [-0.1, 0.1], y: [-0.1, 0.25], theta: [-0.2, 0.2]}
start: {name: above_surface, x: [-1.5, 1.5], y: [2.0, 2.6], theta: [-0.3, 0.3]}
physics: {friction: 0.5, dt: 0.1, substeps: 5}
noise: {model: gaussian, sigma: 0.167}
task: {gamma: 0.98, step_budget: 40}
