# broken: a mass name that starts with a digit
name: Two-mass chain
masses:
  m1: 1.0
  2nd: 1.0
springs:
  k1: {between: [ground, m1], k: 100}
  k2: {between: [m1, 2nd], k: 100}
