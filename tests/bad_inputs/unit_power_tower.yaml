masses: {m1: 1}
springs:
  k1: {between: [ground, m1], k: '1 N/m**9**9**9'}
