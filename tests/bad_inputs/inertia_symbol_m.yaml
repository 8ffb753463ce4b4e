# broken: m used for an inertia (the symbol is J)
inertias:
  disc1: 0.4
  disc2: 2m
shafts:
  s1: {between: [ground, disc1], k: 1.2e4}
  s2: {between: [disc1, disc2], k: 3.0e3}
