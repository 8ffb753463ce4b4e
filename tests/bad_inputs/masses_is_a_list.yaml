# broken: masses as a list, not name: value
name: Two-mass chain
masses:
  - 1.0
  - 1.0
springs:
  k1: {between: [ground, m1], k: 100}
  k2: {between: [m1, m2], k: 100}
