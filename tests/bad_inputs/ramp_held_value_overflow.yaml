# broken: a ramp of 1e308 N/s held from t = 2 s: the value it is held at, 2e308 N, is beyond double
# range (vib static printed nan and inf)
masses: {m1: 1}
springs: {k1: {between: [ground, m1], k: 1}}
forces: {f1: {on: m1, ramp: {slope: 1e308, until: 2}}}
