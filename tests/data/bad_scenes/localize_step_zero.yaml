# expect: 15 'localize.step'
name: bad
body:
  - [[-0.25, -1.0], [0.25, -1.0], [0.25, 0.0], [-0.25, 0.0]]
obstacles:
  - [[-2.6, -1.2], [-0.28, -1.2], [-0.28, 0.0], [-2.6, 0.0]]
workspace:
  x: [-2.0, 2.0]
  y: [-0.1, 3.0]
  theta: [-0.8, 0.8]
goals:
  up: {x: [-0.1, 0.1], y: [1.5, 2.0], theta: [-0.2, 0.2]}
start: {x: [-1.5, 1.5], y: [2.0, 2.6], theta: [-0.3, 0.3]}
physics: {friction: 0.5, dt: 0.1}
localize: {shift_x: [-0.05, 0.05], step: 0}
