# broken: damping ratios wrong length
name: damped chain
masses:
  m1: 1.0
  m2: 1.0
springs:
  k1: {between: [ground, m1], k: 100}
  k2: {between: [m1, m2], k: 100}
damping: {ratios: [0.01, 0.02, 0.03]}
