# examples/duffing_jump.yaml driven at 2.2 Hz by 2 N, SI (docs/nonlinear.md): between its jumps, where
# two steady states exist; from rest it settles on the small one (vib response --poincare).
name: Driven Duffing oscillator
masses: {m: 1}
springs: {k: {between: [ground, m], k: 100, cubic: 1e4}}
dampers: {c: {between: [ground, m], c: 1}}
forces: {f: {on: m, amplitude: 2, frequency_hz: 2.2}}
