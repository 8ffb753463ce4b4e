# Three equal masses between two walls: ground–k–m–k–m–k–m–k–ground.
# Closed form: ω_j = 2√(k/m)·sin(jπ/8), j = 1, 2, 3.
name: Three masses fixed at both ends
masses:
  m1: m
  m2: m
  m3: m
springs:
  k_left:  {between: [ground, m1], k: k}
  k12:     {between: [m1, m2], k: k}
  k23:     {between: [m2, m3], k: k}
  k_right: {between: [m3, ground], k: k}
reference: {m: 0.5, k: 200}
