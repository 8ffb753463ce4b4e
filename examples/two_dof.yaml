# The two-mass chain of the lecture notes (Rao ch. 5): ground–k–m–k–m.
# vib modes gives ω = 0.618 and 1.618 √(k/m), A1/A2 = 0.618 and -1.618.
name: Two-mass chain
masses:                 # a number is kg; "m", "2m", "0.5 m" are multiples of the reference mass
  m1: m
  m2: m
springs:                # between two bodies; "ground" is the fixed support
  k1: {between: [ground, m1], k: k}
  k2: {between: [m1, m2], k: k}
reference: {m: 1.0, k: 1.0}   # numeric values of the symbols: 1 kg and 1 N/m
initial:                      # used by vib response: mass 1 at rest at 0, mass 2 displaced by 1 m
  displacement: {m1: 0.0, m2: 1.0}
  velocity: {m1: 0.0, m2: 0.0}
