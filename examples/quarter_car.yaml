# Quarter-car model: sprung mass (a quarter of the body) on the suspension spring and damper,
# unsprung mass (wheel) on the tyre stiffness; the road moves the ground (base motion).
name: Quarter car
masses:
  body: 250.0         # kg
  wheel: 35.0         # kg
springs:
  suspension: {between: [body, wheel], k: 16000}    # N/m
  tyre: {between: [wheel, ground], k: 160000}       # N/m
dampers:
  shock: {between: [body, wheel], c: 1000}          # N·s/m
base:
  amplitude: 0.01     # m: a 1 cm road undulation
  frequency_hz: 1.5
initial:
  displacement: {body: 0.0, wheel: 0.0}
