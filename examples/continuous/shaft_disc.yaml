# A 20 mm steel shaft, 1 m long, held at one end, with a 0.05 kg·m² disc at the other (vib continuous).
name: Shaft with a disc
member: {kind: shaft, length: 1 m, G: 80 GPa, density: 7800 kg/m^3, J: 1.5708e-8 m^4}
ends:
  left: fixed
  right: {kind: free, rotary_inertia: 0.05 kg*m^2}
