member: {kind: string, length: 1 m, tension: 70 N, mass_per_length: 1 g/m}
ends:
  left: pinned
  right: fixed
