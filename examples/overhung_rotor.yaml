name: Overhung rotor
description: >
  A steel shaft on two bearings with an overhung disc, spinning about x at 3000 rpm
  (vib modes: its whirl modes; vib campbell: over a speed range).
materials: {steel: {E: 211 GPa, density: 7810 kg/m^3, poisson: 0.3}}
sections: {shaft: {shape: circle, d: 50 mm}}
nodes: {A: [0, 0, 0], B: [0.5, 0, 0], C: [0.75, 0, 0]}
rotor: {axis: x, speed: 3000 rpm}                     # the spin axis and the speed used by vib modes
shafts:
  s1: {from: A, to: B, material: steel, section: shaft, elements: 8}   # Timoshenko with gyroscopics
  s2: {from: B, to: C, material: steel, section: shaft, elements: 4}
discs:
  d1: {at: C, mass: 32.6, polar_inertia: 0.178, diametral_inertia: 0.329}
bearings:
  b1: {at: A, kyy: 1.0e7, kzz: 1.0e7, cyy: 500, czz: 500}
  b2: {at: B, k: 1.0e7}
unbalance:
  u1: {at: C, me: 0.001 kg*m, phase_deg: 0}
