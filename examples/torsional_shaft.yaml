# Two discs on a shaft clamped at one end: ground–kt1–J1–kt2–J2 (torsional).
# Inertias in kg·m², shaft stiffnesses in N·m/rad; the coordinates are angles (rad).
name: Two-disc torsional shaft
inertias:
  disc1: 0.4
  disc2: 0.1
shafts:
  shaft1: {between: [ground, disc1], k: 1.2e4}
  shaft2: {between: [disc1, disc2], k: 3.0e3}
