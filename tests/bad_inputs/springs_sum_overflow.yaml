# broken: two springs of 1e308 N/m on one mass: their sum is beyond double range
masses: {m1: 1}
springs:
  k1: {between: [ground, m1], k: 1e308}
  k2: {between: [ground, m1], k: 1e308}
