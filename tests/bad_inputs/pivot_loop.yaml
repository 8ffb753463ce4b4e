name: A loop of pins
bodies:
  a: {mass: 1, position: [0, -1], pivot: {on: b, at: [0, 0]}}
  b: {mass: 1, position: [0, -2], pivot: {on: a, at: [0, -1]}}
gravity: true
