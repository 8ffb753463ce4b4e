# A short, deep steel beam (L/h = 5), pinned at both ends: shear and rotary inertia matter (vib continuous).
name: Deep beam
member:
  kind: beam
  theory: timoshenko
  length: 0.5 m
  E: 200 GPa
  poisson: 0.3
  density: 7800 kg/m^3
  A: 0.01 m^2                  # 100 mm × 100 mm
  I: 8.333e-6 m^4
  shear_coefficient: 0.8333    # 5/6, a rectangle
ends: {left: pinned, right: pinned}
