# broken: 1e-310 kg is a subnormal double; k/m overflows
name: Two-mass chain
masses:
  m1: 1.0
  m2: 1e-310
springs:
  k1: {between: [ground, m1], k: 100}
  k2: {between: [m1, m2], k: 100}
