member:
  kind: beam
  length: 1 m
  E: 200 GPa
  G: 80 GPa
  density: 7800
  A: 0.01
  I: 8.3e-6
ends: {left: pinned, right: pinned}
