# broken: no springs section
masses:
  m1: 1.0
