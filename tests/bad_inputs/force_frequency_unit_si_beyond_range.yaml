# broken: 1e306 kHz is 1e309 Hz: a finite number as written, beyond double range in SI (it was exit 70)
masses: {m1: 1}
springs: {k1: {between: [ground, m1], k: 1}}
forces: {f1: {on: m1, amplitude: 1, frequency: 1e306 kHz}}
