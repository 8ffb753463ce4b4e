# broken: 3e307 Hz is 1.9e308 rad/s, beyond double range
masses: {m1: 1}
springs: {k1: {between: [ground, m1], k: 1}}
forces: {f1: {on: m1, amplitude: 1, frequency_hz: 3e307}}
