# broken: a Python tag (the safe loader refuses it)
name: Two-mass chain
masses:
  m1: 1.0
  m2: !!python/name:os.system
springs:
  k1: {between: [ground, m1], k: 100}
  k2: {between: [m1, m2], k: 100}
