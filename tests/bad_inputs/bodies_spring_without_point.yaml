# bodies spring without point: on a body that rotates, where the spring acts matters
name: bad
bodies:
  m: {mass: 2, inertia: 1, dofs: [x, y, rz]}
springs:
  s: {between: [ground, m], k: 100, direction: x}
