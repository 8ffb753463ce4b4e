# Two masses, the first twice the second: ground–k–2m–k–m.
# Characteristic equation 2λ² - 4λ + 1 = 0, λ = (ω/ω₀)² = 1 ∓ 1/√2.
name: Unequal masses (2m and m)
masses:
  m1: 2m
  m2: m
springs:
  k1: {between: [ground, m1], k: k}
  k2: {between: [m1, m2], k: k}
reference: {m: 5.0, k: 2000}   # m = 5 kg, k = 2 kN/m, so ω₀ = 20 rad/s
