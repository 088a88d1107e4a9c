# A five-sided robot through a corridor only slightly wider than itself (paper, Section V-B).
# The robot is a 0.4 x 1.0 rectangle with one corner of its -y end chamfered: that end is the
# angled side, the +y end the blunt side. theta = 0 enters angled side first, theta = pi blunt first;
# the neutral start (theta = pi/2 +- 0.02, lying across the corridor) is equally far from both: a
# wider theta range would tilt some starts towards one end by more than the two ways differ
# (about 1.3 steps; 0.1 rad of extra turning costs ~1 step).
# Not calibrated yet (docs/reproducing-the-paper.md): the workspace is trimmed to what the task
# visits and the budget is 60 steps.
name: narrow_corridor
description: a chamfered 0.4 x 1.0 robot through a 0.46 wide corridor, either end first
body:
  - [[-0.2, -0.2], [0.0, -0.5], [0.2, -0.5], [0.2, 0.5], [-0.2, 0.5]]
obstacles:
  - [[-2.6, -1.6], [-0.23, -1.6], [-0.23, 0.0], [-2.6, 0.0]]   # left wall
  - [[0.23, -1.6], [2.6, -1.6], [2.6, 0.0], [0.23, 0.0]]       # right wall
workspace:
  x: [-1.2, 1.2]
  y: [-1.1, 1.5]
  theta: [-0.4, 3.5416]
  angular_weight: 0.5
goals:
  angled_first: {x: [-0.1, 0.1], y: [-0.9, -0.55], theta: [-0.2, 0.2]}
  blunt_first: {x: [-0.1, 0.1], y: [-0.9, -0.55], theta: [2.9416, 3.3416]}
start: {name: neutral, x: [-0.2, 0.2], y: [0.9, 1.1], theta: [1.5508, 1.5908]}
physics: {friction: 0.5, dt: 0.1, substeps: 5}
noise: {model: gaussian, sigma: 0.167}
task: {gamma: 0.98, step_budget: 60}
