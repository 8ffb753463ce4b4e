# broken: 1e308 Hz written with its unit: 2π·1e308 rad/s is beyond double range (it was exit 70)
masses: {m1: 1}
springs: {k1: {between: [ground, m1], k: 1}}
forces: {f1: {on: m1, amplitude: 1, frequency: 1e308 Hz}}
