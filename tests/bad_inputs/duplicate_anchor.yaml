# broken: the anchor &w is defined twice
name: Two-mass chain
masses:
  m1: &w 1.0
  m2: &w 2.0
springs:
  k1: {between: [ground, m1], k: 100}
  k2: {between: [m1, m2], k: 100}
