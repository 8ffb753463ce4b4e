member:
  kind: bar
  length: -2 m
  E: 210 GPa
  density: 7850
  A: 1 cm^2
ends: {left: fixed, right: free}
