bodies:
  engine: {mass: 5.0e-324, inertia: [8, 12, 10], dofs: [x, y, rz]}
springs:
  a: {between: [ground, engine], k: [1e5, 1e5, 1e5], at: [0.3, 0.2]}
