# broken: 1e-300 N/m on 1e300 kg; k/m underflows to 0
masses:
  m1: 1e300
springs:
  k1: {between: [ground, m1], k: 1e-300}
