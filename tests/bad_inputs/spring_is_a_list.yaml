# broken: a spring as a list, not a mapping
name: Two-mass chain
masses:
  m1: 1.0
  m2: 1.0
springs:
  k1: {between: [ground, m1], k: 100}
  k2: [m1, m2, 100]
