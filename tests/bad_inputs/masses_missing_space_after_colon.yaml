masses:
  m1:10
springs:
  k1: {between: [ground, m1], k: 1}
