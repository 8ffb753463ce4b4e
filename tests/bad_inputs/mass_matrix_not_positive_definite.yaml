# broken: M is singular
name: Bounce and pitch
dofs: [x, theta]
mass_matrix:
  - [1000, 1000]
  - [1000, 1000]
stiffness_matrix:
  - [40000, 15000]
  - [15000, 67500]
