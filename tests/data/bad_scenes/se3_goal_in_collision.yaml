# expect: 10 goal region 'sunk' is entirely in collision
name: bad3d
space: se3
body:
  - prism: {sides: 8, radius: 0.1, z: [-0.4, 0.0]}
obstacles:
  - box: {min: [-2, -2, -1], max: [2, 2, 0.5]}
workspace: {x: [-1, 1], y: [-1, 1], z: [0, 2], rx: [-0.5, 0.5], ry: [-0.5, 0.5], rz: [-0.5, 0.5]}
goals:
  sunk: {x: [-0.2, 0.2], y: [-0.2, 0.2], z: [0.0, 0.8], rx: [-0.1, 0.1], ry: [-0.1, 0.1], rz: [-0.1, 0.1]}
start: {x: [-0.5, 0.5], y: [-0.5, 0.5], z: [1.0, 1.5], rx: [-0.2, 0.2], ry: [-0.2, 0.2], rz: [-0.2, 0.2]}
physics: {friction: 0.5, dt: 0.1, substeps: 5}
noise: {model: gaussian, sigma: 0.167}
