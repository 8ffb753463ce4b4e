# broken: a gap's clearance below 0
name: Gap oscillator
masses:
  m: 1.0
springs:
  k: {between: [ground, m], k: 100}
  stop: {between: [ground, m], k: 1e5, gap: {clearance: -1 mm, sides: 2}}
