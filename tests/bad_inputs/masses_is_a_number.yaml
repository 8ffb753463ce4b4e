# broken: masses as one number
name: Two-mass chain
masses: 2
springs:
  k1: {between: [ground, m1], k: 100}
  k2: {between: [m1, m2], k: 100}
