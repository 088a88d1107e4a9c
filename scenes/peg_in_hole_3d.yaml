# SE3 peg-in-hole with Coulomb friction and no gravity (issue 14): the SE2 peg_in_hole in 3D.
# A square peg 0.5 x 0.5 x 1.0 grasped at the centre of its top face (the pivot, the body frame's
# origin) into a square hole 1.0 deep. The hole is 0.554 wide: 0.025 of play per side once the
# engine's skins (0.001 per shape, Bullet) touch.
# Noise: the paper's sigma 0.167 of the unit command on every translation component, and on every
# rotation component (rad/s per unit command): with the angular weight 1.0 below a tilt moves the
# peg's tip by about its angle, so rotation noise disturbs the tip as much as translation noise.
name: peg_in_hole_3d
description: a 0.5 x 0.5 x 1.0 square peg grasped at its top into a 0.554 wide, 1.0 deep square hole
space: se3
body:
  - box: {min: [-0.25, -0.25, -1.0], max: [0.25, 0.25, 0.0]}
obstacles:
  - box: {min: [0.277, -2.6, -1.2], max: [2.6, 2.6, 0.0]}      # plate, +x of the hole
  - box: {min: [-2.6, -2.6, -1.2], max: [-0.277, 2.6, 0.0]}    # plate, -x of the hole
  - box: {min: [-0.277, 0.277, -1.2], max: [0.277, 2.6, 0.0]}  # plate, +y of the hole
  - box: {min: [-0.277, -2.6, -1.2], max: [0.277, -0.277, 0.0]}  # plate, -y of the hole
  - box: {min: [-0.277, -0.277, -1.2], max: [0.277, 0.277, -1.0]}  # bottom of the hole
workspace:
  x: [-1.7, 1.7]
  y: [-1.7, 1.7]
  z: [-0.1, 2.8]
  rx: [-0.5, 0.5]
  ry: [-0.5, 0.5]
  rz: [-0.5, 0.5]
  angular_weight: 1.0   # the peg's tip is 1.0 from the pivot: a tilt of t moves it by about t
goals:
  # The peg's tip at least 0.2 into the hole; with 0.025 of play that also bounds x, y and the tilt.
  inserted: {x: [-0.05, 0.05], y: [-0.05, 0.05], z: [-0.1, 0.8], rx: [-0.06, 0.06], ry: [-0.06, 0.06], rz: [-0.1, 0.1]}
start: {name: above_surface, x: [-1.5, 1.5], y: [-1.5, 1.5], z: [2.0, 2.6], rx: [-0.3, 0.3], ry: [-0.3, 0.3], rz: [-0.3, 0.3]}
physics: {friction: 0.5, dt: 0.1, substeps: 5}
noise: {model: gaussian, sigma: 0.167}
task: {gamma: 0.98, step_budget: 40}
# No plan block: SE3 scenes plan at the space's sizes (500 contact samples, 4 outcomes per action,
# 4 flights per option, rounds sized by the plan's own rollouts; space/se3.hpp, docs/se3.md): 100.0%
# of 500 trials, plan under a minute.
