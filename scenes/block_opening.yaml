# A toy block put into a narrow opening (paper, Section V-C and Fig. 1). The block starts tilted;
# the opening is only 0.05 wider than the block (0.02 of play once Box2D's skins touch), so it must
# be squared up on the way in. 40-step budget, as for peg_in_hole.
name: block_opening
description: a tilted 0.8 x 0.5 block into a 0.85 wide, 0.6 deep opening
scale: 1.0   # its sizes were tuned at this scale (the body's largest side, 0.8, would be the default)
body:
  - [[-0.4, -0.5], [0.4, -0.5], [0.4, 0.0], [-0.4, 0.0]]
obstacles:
  - [[-2.6, -0.8], [-0.425, -0.8], [-0.425, 0.0], [-2.6, 0.0]]   # left of the opening
  - [[0.425, -0.8], [2.6, -0.8], [2.6, 0.0], [0.425, 0.0]]       # right of the opening
  - [[-0.425, -0.8], [0.425, -0.8], [0.425, -0.6], [-0.425, -0.6]] # floor of the opening
workspace:
  x: [-2.0, 2.0]
  y: [-0.1, 2.5]
  theta: [-0.8, 0.8]
  angular_weight: 0.5
goals:
  inside: {x: [-0.1, 0.1], y: [-0.1, 0.25], theta: [-0.15, 0.15]}
start: {name: tilted_above, x: [-1.0, 1.0], y: [1.3, 1.8], theta: [0.2, 0.5]}
physics: {friction: 0.5, dt: 0.1, substeps: 5}
noise: {model: gaussian, sigma: 0.167}
task: {gamma: 0.98, step_budget: 40}
