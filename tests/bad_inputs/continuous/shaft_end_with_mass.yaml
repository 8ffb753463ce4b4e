member: {kind: shaft, length: 1 m, G: 80 GPa, density: 7800, J: 1.6e-8 m^4}
ends:
  left: fixed
  right: {kind: free, mass: 2 kg}
