# broken: the reference of m given as m
name: Two-mass chain
masses:
  m1: 1.0
  m2: 1.0
springs:
  k1: {between: [ground, m1], k: 100}
  k2: {between: [m1, m2], k: 100}
reference: {m: m, k: 100}
