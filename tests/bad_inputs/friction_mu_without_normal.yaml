# broken: a friction coefficient without the normal force
name: Friction damper
masses:
  m: 2.0
springs:
  k: {between: [ground, m], k: 200}
dampers:
  floor: {between: [ground, m], mu: 0.3}
