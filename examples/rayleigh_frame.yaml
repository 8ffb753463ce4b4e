# The three-storey shear frame with Rayleigh damping C = αM + βK whose α and β give the first and
# the third mode 5 % each (vib check prints α and β; the second mode gets what they give it).
name: Shear frame, Rayleigh damping from modes 1 and 3
masses: {floor1: 10000, floor2: 10000, floor3: 10000}
springs:
  k1: {between: [ground, floor1], k: 2.0e7}
  k2: {between: [floor1, floor2], k: 2.0e7}
  k3: {between: [floor2, floor3], k: 2.0e7}
damping: {rayleigh: {modes: [1, 3], ratio: 0.05}}
