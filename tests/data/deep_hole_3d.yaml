# A 0.5 x 0.5 x 1.6 square peg at least 0.7 into a 1.5-deep hole with 0.027 of true gap per side (SE3):
# with peg_in_hole_3d's sizes it planned to 0/200 before plans grew where the goal is entered
# (docs/se3.md, Tight and deep holes).
name: deep_hole_3d
description: a 0.5 x 0.5 x 1.6 square peg at least 0.7 into a 0.554 wide, 1.5 deep hole
space: se3
body:
  - box: {min: [-0.25, -0.25, -1.6], max: [0.25, 0.25, 0.0]}
obstacles:
  - box: {min: [0.277, -2.6, -1.7], max: [2.6, 2.6, 0.0]}
  - box: {min: [-2.6, -2.6, -1.7], max: [-0.277, 2.6, 0.0]}
  - box: {min: [-0.277, 0.277, -1.7], max: [0.277, 2.6, 0.0]}
  - box: {min: [-0.277, -2.6, -1.7], max: [0.277, -0.277, 0.0]}
  - box: {min: [-0.277, -0.277, -1.7], max: [0.277, 0.277, -1.5]}
workspace:
  x: [-1.7, 1.7]
  y: [-1.7, 1.7]
  z: [-0.1, 3.4]
  rx: [-0.5, 0.5]
  ry: [-0.5, 0.5]
  rz: [-0.5, 0.5]
  angular_weight: 1.6
goals:
  inserted: {x: [-0.05, 0.05], y: [-0.05, 0.05], z: [0.0, 0.9], rx: [-0.06, 0.06], ry: [-0.06, 0.06], rz: [-0.1, 0.1]}
start: {name: above_surface, x: [-1.5, 1.5], y: [-1.5, 1.5], z: [2.6, 3.2], rx: [-0.3, 0.3], ry: [-0.3, 0.3], rz: [-0.3, 0.3]}
physics: {friction: 0.5, dt: 0.1, substeps: 5}
noise: {model: gaussian, sigma: 0.167}
task: {gamma: 0.98, step_budget: 60}
plan: {composite: {samples: 500, samples_per_action: 4, refine_rounds: 4}}
