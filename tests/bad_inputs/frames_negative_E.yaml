materials:
  steel: {E: -200 GPa, density: 7850 kg/m^3}
sections:
  flat: {shape: rectangle, b: 50 mm, h: 10 mm}
nodes:
  A: [0, 0]
  B: [1, 0]
beams:
  arm: {from: A, to: B, material: steel, section: flat}
supports:
  A: clamped
