# broken: a friction force of 0
name: Friction damper
masses:
  m: 2.0
springs:
  k: {between: [ground, m], k: 200}
dampers:
  floor: {between: [ground, m], friction: 0 N}
