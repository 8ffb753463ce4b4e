# broken: damping ratio and rayleigh
name: damped chain
masses:
  m1: 1.0
  m2: 1.0
springs:
  k1: {between: [ground, m1], k: 100}
  k2: {between: [m1, m2], k: 100}
damping: {ratio: 0.02, alpha: 0.1}
