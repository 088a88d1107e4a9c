# A T-shaped part into a slot, with every key spelled out.
name: t_into_slot
description: a T-shaped part, grasped at the top of its bar, into a slot
body:                               # body frame: the origin is the grasp pivot
  - [[-0.4, -0.2], [0.4, -0.2], [0.4, 0.0], [-0.4, 0.0]]    # the bar of the T
  - [[-0.15, -1.0], [0.15, -1.0], [0.15, -0.2], [-0.15, -0.2]]  # the stem (either winding is fine)
obstacles:                          # world frame; a concave wall is several convex pieces
  - [[-3.0, -1.0], [-0.18, -1.0], [-0.18, 0.0], [-3.0, 0.0]]
  - [[0.18, -1.0], [3.0, -1.0], [3.0, 0.0], [0.18, 0.0]]
workspace:                          # the state space is this box in (x, y, theta)
  x: [-2.0, 2.0]
  y: [0.0, 3.0]
  theta: [-1.0, 1.0]                # radians, not wrapped
  angular_weight: 0.4               # metric: Euclidean on (x, y, 0.4 * theta)
goals:                              # one or more named boxes in (x, y, theta)
  deep: {x: [-0.05, 0.05], y: [0.2, 0.4], theta: [-0.1, 0.1]}
  shallow: {x: [-0.05, 0.05], y: [0.4, 0.7], theta: [-0.1, 0.1]}
start:                              # evaluation draws start poses uniformly from this box
  name: above
  x: [-1.5, 1.5]
  y: [2.0, 2.5]
  theta: [-0.3, 0.3]
physics:
  friction: 0.4                     # Coulomb coefficient, body against obstacles
  dt: 0.1                           # duration of one step of the plan
  substeps: 12                      # at least this many Box2D steps per dt
noise:
  model: gaussian                   # executed twist = command + N(0, diag(sigma^2))
  sigma: [0.167, 0.167, 0.1]        # per axis (vx, vy, omega); one number sets all three
task:
  gamma: 0.98                       # discount per step
  step_budget: 120                  # a trial that has not reached a goal by then fails
