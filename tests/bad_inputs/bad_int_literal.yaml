# broken: 0x_ looks like a hexadecimal integer but has no digits
name: Two-mass chain
masses:
  m1: 1.0
  m2: 0x_
springs:
  k1: {between: [ground, m1], k: 100}
  k2: {between: [m1, m2], k: 100}
