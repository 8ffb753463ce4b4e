# broken: 1e-400 rounds to 0
name: Two-mass chain
masses:
  m1: 1.0
  m2: 1e-400
springs:
  k1: {between: [ground, m1], k: 100}
  k2: {between: [m1, m2], k: 100}
