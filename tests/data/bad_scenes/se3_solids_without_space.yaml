# expect: 4 'body[0]' is an SE3 solid (box): add 'space: se3' to the scene
name: forgot_the_space
body:
  - box: {min: [-0.25, -0.25, -1.0], max: [0.25, 0.25, 0.0]}
obstacles:
  - box: {min: [-2, -2, -1.2], max: [2, 2, 0.0]}
workspace: {x: [-1, 1], y: [-1, 1], z: [0, 2], rx: [-0.5, 0.5], ry: [-0.5, 0.5], rz: [-0.5, 0.5]}
goals:
  low: {x: [-0.2, 0.2], y: [-0.2, 0.2], z: [0.0, 0.3], rx: [-0.1, 0.1], ry: [-0.1, 0.1], rz: [-0.1, 0.1]}
start: {x: [-0.5, 0.5], y: [-0.5, 0.5], z: [1.0, 1.5], rx: [-0.2, 0.2], ry: [-0.2, 0.2], rz: [-0.2, 0.2]}
physics: {friction: 0.5, dt: 0.1}
noise: {model: gaussian, sigma: 0.1}
