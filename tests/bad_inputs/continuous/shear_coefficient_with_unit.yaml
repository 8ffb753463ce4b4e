member:
  kind: beam
  theory: timoshenko
  length: 1 m
  E: 200 GPa
  poisson: 0.3
  density: 7800
  A: 0.01
  I: 8.3e-6
  shear_coefficient: 0.85 m
ends: {left: pinned, right: pinned}
