# broken: K has a negative eigenvalue
name: Bounce and pitch
dofs: [x, theta]
mass_matrix:
  - [1000, 0]
  - [0, 810]
stiffness_matrix:
  - [40000, 90000]
  - [90000, 67500]
