# broken: a gap on a structure's spring (the network form's only)
name: Cantilever with a stop
materials:
  steel: {E: 200 GPa, density: 7850 kg/m^3, poisson: 0.3}
sections:
  flat: {shape: rectangle, b: 50 mm, h: 10 mm}
nodes:
  A: [0, 0]
  B: [1.2 m, 0]
beams:
  arm: {from: A, to: B, material: steel, section: flat, elements: 4}
supports:
  A: clamped
springs:
  stop: {between: [ground, B], k: 5 kN/m, direction: y, gap: {clearance: 1 mm}}
