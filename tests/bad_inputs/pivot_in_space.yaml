name: A pin in space
bodies:
  bob: {mass: 1, inertia: [1, 1, 1], position: [0, -1, 0], pivot: [0, 0]}
gravity: true
