# broken: no dofs
dofs: []
mass_matrix: []
stiffness_matrix: []
