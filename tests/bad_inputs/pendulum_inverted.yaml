name: An inverted pendulum
bodies:
  stick: {mass: 1, position: [0, 1], pivot: [0, 0]}
gravity: true
