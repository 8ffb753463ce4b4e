member: {kind: bar, length: 1 m, E: 210 GPa, density: 7850, A: 1 cm^2}
ends:
  left: fixed
  right: {kind: free, mass: -1 kg}
