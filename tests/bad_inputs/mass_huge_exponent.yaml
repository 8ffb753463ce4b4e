# broken: 1e999999999 (exact arithmetic would need a billion digits)
name: Two-mass chain
masses:
  m1: 1.0
  m2: 1e999999999
springs:
  k1: {between: [ground, m1], k: 100}
  k2: {between: [m1, m2], k: 100}
