# A toy block put into a narrow opening (paper, Section V-C and Fig. 1). The block starts tilted;
# the opening is only 0.06 wider than the block, so it must be squared up on the way in.
name: block_opening
description: a tilted 0.8 x 0.5 block into a 0.86 wide, 0.6 deep opening
body:
  - [[-0.4, -0.5], [0.4, -0.5], [0.4, 0.0], [-0.4, 0.0]]
obstacles:
  - [[-2.6, -0.8], [-0.43, -0.8], [-0.43, 0.0], [-2.6, 0.0]]   # left of the opening
  - [[0.43, -0.8], [2.6, -0.8], [2.6, 0.0], [0.43, 0.0]]       # right of the opening
  - [[-0.43, -0.8], [0.43, -0.8], [0.43, -0.6], [-0.43, -0.6]] # floor of the opening
workspace:
  x: [-2.0, 2.0]
  y: [-0.1, 2.5]
  theta: [-0.8, 0.8]
  angular_weight: 0.5
goals:
  inside: {x: [-0.1, 0.1], y: [-0.1, 0.25], theta: [-0.15, 0.15]}
start: {name: tilted_above, x: [-1.0, 1.0], y: [1.3, 1.8], theta: [0.2, 0.5]}
physics: {friction: 0.5, dt: 0.1, substeps: 10}
noise: {model: gaussian, sigma: 0.167}
task: {gamma: 0.98, step_budget: 100}
