# broken: inertias with springs (torsional systems have shafts)
inertias:
  disc1: 0.4
springs:
  s1: {between: [ground, disc1], k: 1.2e4}
