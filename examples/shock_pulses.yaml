# A 2 kg instrument on a 5 kN/m mount, dropped on a shock machine: a terminal-peak sawtooth of
# 500 N for 11 ms (MIL-STD-810's shape), then a haversine of 300 N for 6 ms at 0.5 s.
name: Shock-test pulses
masses: {box: 2 kg}
springs: {mount: {between: [ground, box], k: 5 kN/m}}
dampers: {pad: {between: [ground, box], c: 10}}
forces:
  sawtooth: {on: box, pulse: {amplitude: 500 N, duration: 11 ms, shape: terminal-peak-sawtooth}}
  bump: {on: box, pulse: {amplitude: 300 N, duration: 6 ms, shape: haversine}, start: 0.5 s}
