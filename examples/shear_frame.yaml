# Three-storey shear frame: floor masses on storey stiffnesses, 2 % modal damping in every mode.
name: Three-storey shear frame
masses:
  floor1: 2m
  floor2: 2m
  floor3: m
springs:
  storey1: {between: [ground, floor1], k: 3k}
  storey2: {between: [floor1, floor2], k: 2k}
  storey3: {between: [floor2, floor3], k: k}
reference: {m: 10000.0, k: 2.0e7}    # kg and N/m
damping: {ratio: 0.02}
initial:
  displacement: {floor1: 0.0, floor2: 0.0, floor3: 0.01}
