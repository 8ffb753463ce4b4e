# A damped hardening (Duffing) oscillator, SI (docs/nonlinear.md): 1 kg on k = 100 N/m and
# k3 = 1e4 N/m^3 with c = 1 N*s/m (zeta = 0.05). Driven by 2 N its resonance leans right and
# folds: a slow sweep up falls off it, a sweep down jumps onto it (vib nfrf).
name: Damped Duffing oscillator
masses: {m: 1}
springs: {k: {between: [ground, m], k: 100, cubic: 1e4}}
dampers: {c: {between: [ground, m], c: 1}}
