# broken: a quoted mass name with a line break
name: Two-mass chain
masses:
  m1: 1.0
  "m\n2": 1.0
springs:
  k1: {between: [ground, m1], k: 100}
  k2: {between: [m1, "m\n2"], k: 100}
