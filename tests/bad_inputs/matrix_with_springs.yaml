# broken: the matrix form mixed with springs
name: Bounce and pitch
dofs: [x, theta]
mass_matrix:
  - [1000, 0]
  - [0, 810]
stiffness_matrix:
  - [40000, 15000]
  - [15000, 67500]
springs:
  k1: {between: [ground, x], k: 100}
