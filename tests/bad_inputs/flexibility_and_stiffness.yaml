name: both matrices
dofs: [x1, x2]
mass_matrix: [[1, 0], [0, 1]]
stiffness_matrix: [[2, -1], [-1, 1]]
flexibility_matrix: [[1, 1], [1, 2]]
