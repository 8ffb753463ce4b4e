# broken: no masses
masses: {}
springs:
  k1: {between: [ground, m1], k: 100}
