# broken: 'velocities' for 'velocity'
name: Two-mass chain
masses:
  m1: 1.0
  m2: 1.0
springs:
  k1: {between: [ground, m1], k: 100}
  k2: {between: [m1, m2], k: 100}
initial:
  displacement: {m1: 0.0, m2: 1.0}
  velocities: {m1: 0.0, m2: 0.0}
