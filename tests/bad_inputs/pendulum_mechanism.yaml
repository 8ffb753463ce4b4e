name: A pendulum without gravity or spring
bodies:
  bob: {mass: 1, position: [0, -1], pivot: [0, 0]}
