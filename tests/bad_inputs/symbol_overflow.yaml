# broken: 1e300 m with m = 1e300 kg overflows
name: Two-mass chain
masses:
  m1: 1.0
  m2: 1e300 m
springs:
  k1: {between: [ground, m1], k: 100}
  k2: {between: [m1, m2], k: 100}
reference: {m: 1e300, k: 100}
