# peg_in_hole_3d with 0.008 of play per side (1.6% of the width; real parts: 0.6-1.6%) and a goal
# 0.02 wide in x and y: few of the goal region's poses are valid (goal sampling by rejection stalled).
name: tight_hole_3d
description: peg_in_hole_3d with 0.008 of play per side (1.6% of the width)
space: se3
body:
  - box: {min: [-0.25, -0.25, -1.0], max: [0.25, 0.25, 0.0]}
obstacles:
  - box: {min: [0.260, -2.6, -1.2], max: [2.6, 2.6, 0.0]}
  - box: {min: [-2.6, -2.6, -1.2], max: [-0.260, 2.6, 0.0]}
  - box: {min: [-0.260, 0.260, -1.2], max: [0.260, 2.6, 0.0]}
  - box: {min: [-0.260, -2.6, -1.2], max: [0.260, -0.260, 0.0]}
  - box: {min: [-0.260, -0.260, -1.2], max: [0.260, 0.260, -1.0]}
workspace:
  x: [-1.7, 1.7]
  y: [-1.7, 1.7]
  z: [-0.1, 2.8]
  rx: [-0.5, 0.5]
  ry: [-0.5, 0.5]
  rz: [-0.5, 0.5]
  angular_weight: 1.0
goals:
  inserted: {x: [-0.02, 0.02], y: [-0.02, 0.02], z: [-0.1, 0.8], rx: [-0.06, 0.06], ry: [-0.06, 0.06], rz: [-0.1, 0.1]}
start: {name: above_surface, x: [-1.5, 1.5], y: [-1.5, 1.5], z: [2.0, 2.6], rx: [-0.3, 0.3], ry: [-0.3, 0.3], rz: [-0.3, 0.3]}
physics: {friction: 0.5, dt: 0.1, substeps: 5}
noise: {model: gaussian, sigma: 0.167}
task: {gamma: 0.98, step_budget: 40}
plan: {composite: {samples: 500, samples_per_action: 4, refine_rounds: 4}}
