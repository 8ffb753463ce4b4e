# broken: a rotor of 5e-324 kg (the smallest subnormal) on bearings of 1e6 N/m: the mass-scaled K
# overflows (the eigensolver failed to converge, exit 70; found by tests/io/test_fuzz.py)
name: Rigid rotor in two bearings
bodies:
  rotor:
    mass: 5.0e-324
    inertia: [0.3, 0.8, 0.8]
    position: [0, 0, 0]
    dofs: [y, z, ry, rz]
springs:
  bearing_A: {between: [ground, rotor], k: [0, 2.0e6, 3.0e6], at: [-0.3, 0, 0]}
  bearing_B: {between: [ground, rotor], k: [0, 1.2e6, 2.5e6], at: [0.4, 0, 0]}
