# expect: 4 polygon 'body[0]' is too small for Box2D
name: bad
body:
  - [[0.0, 0.0], [1.0, 0.0], [1.0, 0.01], [0.0, 0.01]]   # 0.01 thick: 1% of the body's size
obstacles:
  - [[-2.6, -1.2], [-0.28, -1.2], [-0.28, 0.0], [-2.6, 0.0]]
workspace:
  x: [-2.0, 2.0]
  y: [-0.1, 3.0]
  theta: [-0.8, 0.8]
goals:
  up: {x: [-0.1, 0.1], y: [1.5, 2.0], theta: [-0.2, 0.2]}
start: {x: [-1.5, 1.5], y: [2.0, 2.6], theta: [-0.3, 0.3]}
physics: {friction: 0.5, dt: 0.1, substeps: 10}
