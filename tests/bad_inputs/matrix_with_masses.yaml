# broken: the matrix form mixed with masses
name: Bounce and pitch
dofs: [x, theta]
mass_matrix:
  - [1000, 0]
  - [0, 810]
stiffness_matrix:
  - [40000, 15000]
  - [15000, 67500]
masses:
  m1: 1.0
