# broken: three dofs, 2x2 matrices
name: Bounce and pitch
dofs: [x, theta, y]
mass_matrix:
  - [1000, 0]
  - [0, 810]
stiffness_matrix:
  - [40000, 15000]
  - [15000, 67500]
