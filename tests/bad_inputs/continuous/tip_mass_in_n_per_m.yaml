member: {kind: beam, length: 0.5 m, E: 210 GPa, density: 7850 kg/m^3, A: 1e-4 m^2, I: 8.33e-10 m^4}
ends:
  left: clamped
  right: {kind: free, mass: 2 N/m}
