name: A double pendulum at large angles
bodies:
  upper: {mass: 1, position: [0, -1], pivot: [0, 0], large_angle: true}
  lower: {mass: 1, position: [0, -2], pivot: {on: upper, at: [0, -1]}}
gravity: true
