# broken: a force-deflection law whose force falls
name: Piecewise spring
masses:
  m: 1.0
springs:
  s: {between: [ground, m], law: [[-1, -100], [0, 0], [0.5, 80], [1, 60]]}
