# a free-free pair: its flexibility does not exist, and this "flexibility" is singular
name: singular flexibility
dofs: [x1, x2]
mass_matrix: [[1, 0], [0, 1]]
flexibility_matrix: [[1, 1], [1, 1]]
