masses: {m: 1}
springs: {k: {between: [ground, m], k: 1}}
discs:
  d1: {at: m, mass: 1, polar_inertia: 0.1, diametral_inertia: 0.1}
