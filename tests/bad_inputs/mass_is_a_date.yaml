# broken: YAML reads 2024-01-31 as a date
name: Two-mass chain
masses:
  m1: 1.0
  m2: 2024-01-31
springs:
  k1: {between: [ground, m1], k: 100}
  k2: {between: [m1, m2], k: 100}
