# A tuned vibration absorber: a machine (main mass) on its mount, driven near resonance,
# with a small mass on a spring tuned to the driving frequency: √(k2/m2) = √(200/0.5) = 20 rad/s.
# The main mass's receptance has its anti-resonance there (it stands still; the absorber
# moves -F/k2). The mount has a little damping.
name: Tuned vibration absorber
masses:
  main: 10.0          # kg
  absorber: 0.5       # kg
springs:
  k1: {between: [ground, main], k: 4000}      # N/m: the main mass alone resonates at 20 rad/s
  k2: {between: [main, absorber], k: 200}     # N/m: tuned, √(k2/m2) = 20 rad/s
dampers:
  c1: {between: [ground, main], c: 2.0}       # N·s/m
forces:
  drive: {on: main, amplitude: 10.0, omega_rad_s: 20.0}   # N, at the tuned frequency
initial:
  displacement: {main: 0.0, absorber: 0.0}
