# Three equal masses at L/4, L/2, 3L/4 of a simply supported beam (Rao): influence coefficients
# a_ij in units of L³/(768 EI), here with L³/(768 EI) = 1 m/N and m = 1 kg.
name: Three masses on a simply supported beam
dofs: [x1, x2, x3]
mass_matrix: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
flexibility_matrix: [[9, 11, 7], [11, 16, 11], [7, 11, 9]]
