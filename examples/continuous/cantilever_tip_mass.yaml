# A steel cantilever, 0.5 m of 10 mm × 10 mm bar, with a 2.5 kg body at its free end (vib continuous).
name: Cantilever with a tip mass
member: {kind: beam, theory: euler-bernoulli, length: 0.5 m, E: 210 GPa, density: 7850 kg/m^3,
         A: 1e-4 m^2, I: 8.33e-10 m^4}
ends:
  left: clamped
  right: {kind: free, mass: 2.5 kg, rotary_inertia: 0.001 kg*m^2}
