# broken: a word in a matrix
name: Bounce and pitch
dofs: [x, theta]
mass_matrix:
  - [1000, 0]
  - [0, heavy]
stiffness_matrix:
  - [40000, 15000]
  - [15000, 67500]
