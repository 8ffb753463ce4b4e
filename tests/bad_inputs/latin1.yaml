# broken: Latin-1, not UTF-8 (the e-acute of 'Systeme')
name: Système à deux masses
masses:
  m1: 1.0
  m2: 1.0
springs:
  k1: {between: [ground, m1], k: 100}
  k2: {between: [m1, m2], k: 100}
