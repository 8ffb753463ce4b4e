# broken: base without ground
name: free pair
masses: {a: 1.0, b: 1.0}
springs:
  k: {between: [a, b], k: 10}
base: {amplitude: 0.01, frequency_hz: 1.0}
