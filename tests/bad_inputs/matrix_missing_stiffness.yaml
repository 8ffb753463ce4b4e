# broken: no stiffness_matrix
name: Bounce and pitch
dofs: [x, theta]
mass_matrix:
  - [1000, 0]
  - [0, 810]
