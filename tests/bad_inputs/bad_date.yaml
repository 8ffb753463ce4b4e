# broken: a date with month 13
name: Two-mass chain
masses:
  m1: 1.0
  m2: 2024-13-45
springs:
  k1: {between: [ground, m1], k: 100}
  k2: {between: [m1, m2], k: 100}
