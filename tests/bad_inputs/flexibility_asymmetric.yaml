name: asymmetric flexibility
dofs: [x1, x2]
mass_matrix: [[1, 0], [0, 1]]
flexibility_matrix: [[1, 0.5], [0.4, 2]]
