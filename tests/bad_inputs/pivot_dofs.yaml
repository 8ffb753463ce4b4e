name: A pendulum that translates
bodies:
  bob: {mass: 1, position: [0, -1], pivot: [0, 0], dofs: [x, rz]}
gravity: true
