# A steel flat bar, 1.2 m long, clamped at A, carrying a 2.5 kg mass at its tip B on a spring to
# the ground (docs/structures.md). 10 Euler-Bernoulli elements, consistent mass.
name: Cantilever with a tip mass
materials:
  steel: {E: 200 GPa, density: 7850 kg/m^3, poisson: 0.3}
sections:
  flat: {shape: rectangle, b: 50 mm, h: 10 mm}
nodes:
  A: [0, 0]
  B: [1.2 m, 0]
beams:
  arm: {from: A, to: B, material: steel, section: flat, elements: 10}
supports:
  A: clamped
bodies:
  tip: {mass: 2.5 kg, inertia: 0.001 kg*m^2, at: B}
springs:
  k1: {between: [ground, B], k: 5 kN/m, direction: y}
