# broken: K entries whose row sums overflow
name: Bounce and pitch
dofs: [x, theta]
mass_matrix:
  - [1000, 0]
  - [0, 810]
stiffness_matrix:
  - [1.0e+308, -1.0e+308]
  - [-1.0e+308, 1.0e+308]
