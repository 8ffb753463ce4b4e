# broken: force negative frequency
name: damped chain
masses:
  m1: 1.0
  m2: 1.0
springs:
  k1: {between: [ground, m1], k: 100}
  k2: {between: [m1, m2], k: 100}
forces:
  f1: {on: m1, amplitude: 1.0, frequency_hz: -2}
