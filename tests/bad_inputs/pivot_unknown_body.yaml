name: A pin on an unknown body
bodies:
  bob: {mass: 1, position: [0, -1], pivot: {on: cart, at: [0, 0]}}
gravity: true
