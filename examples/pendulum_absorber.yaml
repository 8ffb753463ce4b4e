name: Pendulum absorber (a pendulum hanging from a mass on a spring)
description: >
  A 20 kg mass on a 392.4 N/m spring (√(k/M) = 4.429 rad/s) carries a 2 kg bob on a 0.5 m pin
  (√(g/l) = 4.429 rad/s, tuned to it): a force on the mass at that frequency leaves it still.
bodies:
  cart: {mass: 20, position: [0, 0], dofs: [x]}               # a mass that moves along x only
  bob: {mass: 2, position: [0, -0.5], pivot: {on: cart, at: [0, 0]}}   # a point mass on a pin
springs:
  k: {between: [ground, cart], k: 392.4, at: [0, 0], direction: x}
gravity: 9.81
